// Checks of numeric option values that say what is wrong in plain words, as CLI11 reports them
// ("--turn: 'abc' is not a number", "--frames: 0 is outside 1 to 1000000"). CLI11's own Range
// check reports a word that is no number as out of range, which misleads.
#pragma once

#include <optional>
#include <string_view>

#include <CLI/CLI.hpp>
#include <glm/vec3.hpp>

namespace lambert {

// A finite decimal number (as strtod reads it, the whole word) in [lo, hi].
CLI::Validator number_in(double lo, double hi);
// A decimal integer (an optional sign and digits) in [lo, hi].
CLI::Validator integer_in(long long lo, long long hi);
// Three finite numbers separated by commas, "X,Y,Z" (spaces around them allowed).
CLI::Validator vec3_text();

// The value of a word number_in accepted; nullopt for anything else.
std::optional<double> parse_number(std::string_view text);
// The value of a word vec3_text accepted; nullopt for anything else.
std::optional<glm::dvec3> parse_vec3(std::string_view text);

}  // namespace lambert
