// Suggestions for mistyped options and subcommands: "did you mean --camera-position?".
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace CLI {
class App;
}

namespace lambert {

// Optimal-string-alignment distance: insertions, deletions, substitutions and swaps of two
// neighbouring characters each cost 1.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidates nearest to `word` (at most three, in the candidates' order), when they are near
// enough to be a typo: distance ≤ 1 for words of up to 4 characters, ≤ 2 up to 8, ≤ 3 beyond,
// and less than the shorter word's length (some of it kept). Empty when none is.
std::vector<std::string> nearest_words(std::string_view word, const std::vector<std::string>& candidates);

// For each argument that `app`'s parsed subcommand (or `app` itself) did not expect and that looks
// like an option ("--camra-position", "--fvo=40"), a line "lambert: unknown option '--camra-position';
// did you mean --camera-position?" — only for arguments with a near option. Empty when none.
std::string unknown_option_hints(const CLI::App& app);

// " (did you mean render?)" when an unknown subcommand is near one, else "".
std::string subcommand_hint(const CLI::App& app, std::string_view name);

}  // namespace lambert
