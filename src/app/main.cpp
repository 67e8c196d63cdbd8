// lambert's command line: subcommands; errors become messages and exit codes in
// run_reporting_errors (app/error_exit.hpp).
#include <cstdio>

#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "app/error_exit.hpp"
#include "app/exit_codes.hpp"
#include "app/option_suggest.hpp"
#include "app/top_level.hpp"

int main(int argc, char** argv) {
    using namespace lambert;
    // Whole lines, in order, whether stdout and stderr are terminals, pipes or files.
    std::setvbuf(stdout, nullptr, _IOLBF, BUFSIZ);
    std::setvbuf(stderr, nullptr, _IOLBF, BUFSIZ);
    CLI::App app{"lambert: the classic ambient + diffuse lighting model on Vulkan (headless on lavapipe)"};
    app.require_subcommand(1);
    add_top_level_options(app);  // --version, and `lambert help` in the footer
    // Added in the order the help and the messages for unknown subcommands list them.
    const Action render = add_render_command(app);
#ifdef LAMBERT_HAS_VIEWER
    const Action view = add_view_command(app);
#endif
    const Action check_shaders = add_check_shaders_command(app);
    const Action diff = add_diff_command(app);
    const Action bench = add_bench_command(app);

    if (const auto code = handle_top_level(app, argc, argv)) return *code;  // help, missing or unknown subcommand
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {  // --help, --help-all, --version
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        if (dynamic_cast<const CLI::ExtrasError*>(&e)) std::fputs(unknown_option_hints(app).c_str(), stderr);
        return kExitUsage;
    }

    return run_reporting_errors([&] {
        if (app.got_subcommand("render")) return render();
        if (app.got_subcommand("check-shaders")) return check_shaders();
        if (app.got_subcommand("diff")) return diff();
        if (app.got_subcommand("bench")) return bench();
#ifdef LAMBERT_HAS_VIEWER
        if (app.got_subcommand("view")) return view();
#endif
        return int(kExitUsage);
    });
}
