// The analytic texel lookup of the texture tests: sRGB decoding by its formula (IEC 61966-2-1),
// nearest and bilinear lookup with the Vulkan specification's texel coordinates (u * W - 0.5 for
// linear) and its wrap functions (repeat, clamp to edge, mirrored repeat), computed from the
// texel codes alone. For a magnified texture (level 0 and the magnification filter decide).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include <glm/vec3.hpp>

#include "scene/texture.hpp"

namespace lambert::test {

// The texel index after wrapping (Vulkan: repeat, clamp to edge, mirrored repeat).
inline int wrap_texel(int i, int size, TextureWrap w) {
    switch (w) {
        case TextureWrap::ClampToEdge: return std::clamp(i, 0, size - 1);
        case TextureWrap::MirroredRepeat: {
            const int m = ((i % (2 * size)) + 2 * size) % (2 * size) - size;
            return (size - 1) - (m >= 0 ? m : -(1 + m));
        }
        default: return ((i % size) + size) % size;
    }
}

// `codes(x, y)` gives the sRGB codes (const uint8_t[3]) of texel (x, y) of a W x H image.
template <int W, int H, class Codes>
glm::dvec3 linear_texel(int x, int y, const TextureSampler& s, const Codes& codes) {
    const uint8_t* c = codes(wrap_texel(x, W, s.wrap_u), wrap_texel(y, H, s.wrap_v));
    return {srgb_to_linear(c[0] / 255.0), srgb_to_linear(c[1] / 255.0), srgb_to_linear(c[2] / 255.0)};
}

// The filtered linear colour at (u, v) (v down the image's rows), or nullopt for a nearest lookup
// within 0.05 texel of a texel edge (the rasterizer's coordinate may fall on either side).
template <int W, int H, class Codes>
std::optional<glm::dvec3> texel_lookup(double u, double v, const TextureSampler& s, const Codes& codes) {
    const double x = u * W, y = v * H;
    if (s.mag == TextureFilter::Nearest) {
        const double fx = x - std::floor(x), fy = y - std::floor(y);
        if (fx < 0.05 || fx > 0.95 || fy < 0.05 || fy > 0.95) return std::nullopt;
        return linear_texel<W, H>(int(std::floor(x)), int(std::floor(y)), s, codes);
    }
    const double bx = x - 0.5, by = y - 0.5;
    const int i = int(std::floor(bx)), j = int(std::floor(by));
    const double a = bx - i, b = by - j;
    return (1 - a) * (1 - b) * linear_texel<W, H>(i, j, s, codes) + a * (1 - b) * linear_texel<W, H>(i + 1, j, s, codes) +
           (1 - a) * b * linear_texel<W, H>(i, j + 1, s, codes) + a * b * linear_texel<W, H>(i + 1, j + 1, s, codes);
}

}  // namespace lambert::test
