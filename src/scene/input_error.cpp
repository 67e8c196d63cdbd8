#include "scene/input_error.hpp"

#include <cstdio>

namespace lambert {

std::string quote_input(std::string_view text, std::size_t max) {
    std::string out;
    const std::size_t n = text.size() < max ? text.size() : max;
    out.reserve(n + 32);
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c != 0x7F) {  // UTF-8 passes; control bytes (terminal escapes) do not
            out += static_cast<char>(c);
        } else {
            char hex[5];
            std::snprintf(hex, sizeof hex, "\\x%02X", c);
            out += hex;
        }
    }
    if (n < text.size()) out += "... (" + std::to_string(text.size() - n) + " more bytes)";
    return out;
}

}  // namespace lambert
