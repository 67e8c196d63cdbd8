// The textured floor of `lambert bench accuracy`: a large plane seen at a grazing angle, textured
// with a checker whose squares are whole texels, so that the texture is an analytic function of
// the texture coordinates (the image is exact: the checker sampled at texel centres, and constant
// over each texel); and the texture filters the bench compares on it, one configuration each.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "image/image.hpp"
#include "math/lighting_model.hpp"
#include "scene/scene.hpp"
#include "scene/texture.hpp"

namespace lambert::bench {

// The plane y = 0 (normal +y, seen from above) with texture coordinates u = x / tile, v = z / tile,
// texel coordinates s = u * texels, t = v * texels (the image repeats). The colour at (s, t) is
// colors[(floor(s / square) + floor(t / square)) mod 2]; the image's texel (i, j) (row j) is that
// of its centre, (i + 0.5, j + 0.5). The renderer draws the rectangle |x| <= half_width,
// z_min <= z <= z_max, which covers the frame.
struct TexturedPlane {
    uint32_t texels = 64;  // the image is texels x texels, a multiple of 2 * square
    uint32_t square = 4;   // checker squares of square x square texels
    std::array<std::array<uint8_t, 3>, 2> codes{};  // sRGB codes of the two colours
    double tile = 1.0;     // world size of one repeat of the image, along x and z
    double half_width = 1.0, z_min = -1.0, z_max = 1.0;
    Material material = Material::colored(glm::dvec3(1.0));  // the texel multiplies its ambient and diffuse


    // 0 or 1: the colour at texel coordinates (s, t).
    int colour_at(double s, double t) const;
    // Colour `index` in linear light: each code decoded by sRGB's formula (IEC 61966-2-1).
    glm::dvec3 linear(int index) const;
};

// The image: texels x texels RGBA, alpha 255.
RgbaImage checker_image(const TexturedPlane& plane);

// The floor as a renderer draws it: one quad (two triangles) with normals +y and texture
// coordinates (x, z) / tile, drawn with the plane's material and the image through `sampler`.
// Lighting and camera are left at their defaults.
Scene floor_scene(const TexturedPlane& plane, const TextureSampler& sampler);

// The texture filters of the bench, one configuration row each on the textured floor. None: an
// untextured scene's configuration.
enum class Filter : uint8_t {
    None,
    Nearest,    // nearest texel of the base level (glTF NEAREST: no mipmaps)
    Linear,     // bilinear on the base level only (glTF LINEAR: mipmapMode none)
    Bilinear,   // bilinear in the nearest mip level (LINEAR_MIPMAP_NEAREST)
    Trilinear,  // bilinear in the two nearest levels, blended (LINEAR_MIPMAP_LINEAR), anisotropy off
    Aniso2,     // trilinear with maxAnisotropy 2
    Aniso16     // trilinear with maxAnisotropy 16
};

// "nearest", "linear", "bilinear", "trilinear", "aniso2x", "aniso16x" ("" for None).
const char* filter_key(Filter f);
// For reports, e.g. "bilinear, nearest mip".
const char* filter_name(Filter f);
std::optional<Filter> filter_from_key(const std::string& key);
// The sampler of a filter: repeat in u and v; anisotropy explicitly off (1) or the filter's.
TextureSampler sampler_for(Filter f);

}  // namespace lambert::bench
