#include "app/size_option.hpp"

#include <charconv>

namespace lambert {

std::optional<Extent> parse_size(std::string_view text) {
    const auto x = text.find('x');
    if (x == std::string_view::npos) return std::nullopt;
    auto number = [](std::string_view s) -> std::optional<uint32_t> {
        if (s.empty() || s.size() > 10) return std::nullopt;
        uint32_t v = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc() || end != s.data() + s.size() || v == 0 || v >= (1u << 31)) return std::nullopt;
        return v;
    };
    const auto w = number(text.substr(0, x));
    const auto h = number(text.substr(x + 1));
    if (!w || !h) return std::nullopt;
    return Extent{*w, *h};
}

}  // namespace lambert
