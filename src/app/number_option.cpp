#include "app/number_option.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace lambert {
namespace {

std::string in_quotes(const std::string& s) {
    std::string q = "'";
    for (const char c : s.substr(0, 64)) q += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
    return q + (s.size() > 64 ? "...'" : "'");
}

std::string shown(double v) {
    std::string s = std::to_string(v);
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    return s;
}

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    return s;
}

}  // namespace

std::optional<double> parse_number(std::string_view text) {
    const std::string s(text);
    if (s.empty() || s.front() == ' ' || s.front() == '\t' || s.front() == '\n') return std::nullopt;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::optional<glm::dvec3> parse_vec3(std::string_view text) {
    glm::dvec3 v;
    for (int i = 0; i < 3; ++i) {
        const std::size_t comma = text.find(',');
        if ((comma == std::string_view::npos) != (i == 2)) return std::nullopt;
        const auto x = parse_number(trimmed(text.substr(0, comma)));
        if (!x) return std::nullopt;
        v[i] = *x;
        if (comma != std::string_view::npos) text.remove_prefix(comma + 1);
    }
    return v;
}

CLI::Validator number_in(double lo, double hi) {
    return CLI::Validator(
        [lo, hi](std::string& s) -> std::string {
            const auto v = parse_number(s);
            if (!v) return in_quotes(s) + " is not a number";
            if (*v < lo || *v > hi) return s + " is outside " + shown(lo) + " to " + shown(hi);
            return {};
        },
        "NUMBER in " + shown(lo) + " .. " + shown(hi));
}

CLI::Validator integer_in(long long lo, long long hi) {
    return CLI::Validator(
        [lo, hi](std::string& s) -> std::string {
            const std::size_t sign = !s.empty() && (s[0] == '+' || s[0] == '-') ? 1 : 0;
            if (s.size() == sign || s.find_first_not_of("0123456789", sign) != std::string::npos) {
                return parse_number(s) ? s + " is not a whole number" : in_quotes(s) + " is not a number";
            }
            errno = 0;
            const long long v = std::strtoll(s.c_str(), nullptr, 10);
            if (errno == ERANGE || v < lo || v > hi) return s + " is outside " + std::to_string(lo) + " to " + std::to_string(hi);
            return {};
        },
        "INTEGER in " + std::to_string(lo) + " .. " + std::to_string(hi));
}

CLI::Validator vec3_text() {
    return CLI::Validator(
        [](std::string& s) -> std::string {
            if (!parse_vec3(s)) return in_quotes(s) + " is not X,Y,Z (three numbers separated by commas)";
            return {};
        },
        "X,Y,Z");
}

}  // namespace lambert
