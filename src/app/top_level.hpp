// The top level of lambert's command line, around CLI11's parsing of the subcommands:
//   lambert --version          "lambert 0.1.0 (git 8776aff)", or "lambert 0.1.0" for a build
//                              without git information; exit 0
//   lambert help [SUBCOMMAND]  the top-level help, or that subcommand's; exit 0
//   lambert                    "lambert: a subcommand is required; the subcommands are: ..."; exit 2
//   lambert x ...              "lambert: unknown subcommand 'x'; the subcommands are: ..."; exit 2
#pragma once

#include <optional>
#include <string>

namespace CLI { class App; }

namespace lambert {

// The text `--version` prints (without the newline).
std::string version_text();

// Adds --version and the footer that mentions `lambert help`; call before the subcommands.
void add_top_level_options(CLI::App& app);

// Looks at the first argument only, before app.parse(): handles `help`, a missing and an unknown
// subcommand, printing as above, and returns the exit code. nullopt: let CLI11 parse (the first
// argument is a subcommand, or an option such as --help or --version).
std::optional<int> handle_top_level(const CLI::App& app, int argc, const char* const* argv);

}  // namespace lambert
