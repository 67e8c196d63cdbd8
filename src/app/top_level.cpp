#include "app/top_level.hpp"

#include <cstdio>
#include <string_view>

#include <CLI/CLI.hpp>

#include "app/build_info.hpp"
#include "app/exit_codes.hpp"
#include "app/option_suggest.hpp"

namespace lambert {
namespace {

// "render, view, check-shaders, bench": the subcommands in the order they were added.
std::string subcommand_names(const CLI::App& app) {
    std::string names;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
        names += (names.empty() ? "" : ", ") + sub->get_name();
    return names;
}

const CLI::App* find_subcommand(const CLI::App& app, std::string_view name) {
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
        if (sub->get_name() == name) return sub;
    return nullptr;
}

int usage_error(const CLI::App& app, const std::string& what) {
    std::fprintf(stderr, "lambert: %s; the subcommands are: %s (lambert help for more)\n", what.c_str(),
                 subcommand_names(app).c_str());
    return kExitUsage;
}

}  // namespace

std::string version_text() {
    std::string text = "lambert " + std::string(build_info::version());
    if (!build_info::git_describe().empty()) text += " (git " + std::string(build_info::git_describe()) + ")";
    return text;
}

void add_top_level_options(CLI::App& app) {
    app.name("lambert");  // help shows "lambert render", whatever argv[0] is
    app.set_version_flag("--version", version_text, "Print the version and exit");
    app.footer("`lambert help SUBCOMMAND` or `lambert SUBCOMMAND --help` prints the options of a subcommand.");
}

std::optional<int> handle_top_level(const CLI::App& app, int argc, const char* const* argv) {
    if (argc < 2) return usage_error(app, "a subcommand is required");
    const std::string_view first = argv[1];
    if (first.starts_with('-')) return std::nullopt;
    if (find_subcommand(app, first)) return std::nullopt;
    if (first != "help") return usage_error(app, "unknown subcommand '" + std::string(first) + "'" + subcommand_hint(app, first));
    if (argc == 2) {
        std::fputs(app.help().c_str(), stdout);
        return kExitOk;
    }
    const CLI::App* sub = find_subcommand(app, argv[2]);
    if (!sub || argc > 3) return usage_error(app, "help: unknown subcommand '" + std::string(argv[2]) + "'" + subcommand_hint(app, argv[2]));
    std::fputs(sub->help(app.get_name()).c_str(), stdout);
    return kExitOk;
}

}  // namespace lambert
