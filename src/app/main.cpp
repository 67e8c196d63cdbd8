// lambert's command line: subcommands, and the one place where errors become messages and exit
// codes.
#include <csignal>
#include <cstdio>
#include <exception>
#include <new>

#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/interrupt.hpp"
#include "app/top_level.hpp"
#include "image/png_io.hpp"
#include "scene/camera_request.hpp"
#include "scene/input_error.hpp"
#include "vk/check.hpp"

int main(int argc, char** argv) {
    using namespace lambert;
    CLI::App app{"lambert: the classic ambient + diffuse lighting model on Vulkan (headless on lavapipe)"};
    app.require_subcommand(1);
    add_top_level_options(app);  // --version, and `lambert help` in the footer
    // Added in the order the help and the messages for unknown subcommands list them.
    const Action render = add_render_command(app);
#ifdef LAMBERT_HAS_VIEWER
    const Action view = add_view_command(app);
#endif
    const Action check_shaders = add_check_shaders_command(app);
    const Action bench = add_bench_command(app);

    if (const auto code = handle_top_level(app, argc, argv)) return *code;  // help, missing or unknown subcommand
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {  // --help, --help-all, --version
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return kExitUsage;
    }

    try {
        if (app.got_subcommand("render")) return render();
        if (app.got_subcommand("check-shaders")) return check_shaders();
        if (app.got_subcommand("bench")) return bench();
#ifdef LAMBERT_HAS_VIEWER
        if (app.got_subcommand("view")) return view();
#endif
        return kExitUsage;
    } catch (const Interrupted& e) {
        std::fprintf(stderr, "lambert: %s: stopped at a safe point, no partial file left\n", e.what());
        return interrupt_exit_code(e.signal());
    } catch (const CameraRequestError& e) {  // camera options this scene cannot meet
        std::fprintf(stderr, "lambert: %s\n", e.what());
        return kExitUsage;
    } catch (const InputError& e) {
        std::fprintf(stderr, "lambert: %s\n", e.what());
        return kExitInput;
    } catch (const vk::NoDeviceError& e) {
        std::fprintf(stderr, "lambert: %s\n", e.what());
        return kExitNoDevice;
    } catch (const vk::VulkanError& e) {
        std::fprintf(stderr, "lambert: Vulkan error: %s\n", e.what());
        return kExitVulkan;
    } catch (const ImageFileError& e) {
        std::fprintf(stderr, "lambert: %s\n", e.what());
        return kExitOutput;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "lambert: out of memory\n");
        return kExitInternal;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lambert: internal error: %s\n", e.what());
        return kExitInternal;
    }
}
