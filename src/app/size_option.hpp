// Parsing of WIDTHxHEIGHT sizes.
#pragma once

#include <optional>
#include <string_view>

#include "math/camera.hpp"

namespace lambert {

// "1920x1080" -> {1920, 1080}. Both numbers decimal, >= 1 and < 2^31; nothing else allowed.
std::optional<Extent> parse_size(std::string_view text);

}  // namespace lambert
