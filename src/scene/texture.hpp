// Textures of a scene: decoded images (8-bit RGBA, sRGB-encoded as base-colour textures are) and
// the textures that sample them, each an image with a sampler. A Draw names at most one base
// colour texture, which multiplies its material's ambient and diffuse colours (with the vertex
// colours, if the mesh has them), read at the mesh's texture coordinates (Mesh::uvs).
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "image/image.hpp"

namespace lambert {

enum class TextureFilter { Nearest, Linear };
enum class TextureWrap { Repeat, ClampToEdge, MirroredRepeat };

// glTF's sampler (its defaults when the file gives none): magnification and minification
// filters, the filter between mip levels (none: only the base level is read, as glTF's NEAREST
// and LINEAR minification filters say), and the wrap mode along u (S) and v (T).
struct TextureSampler {
    TextureFilter mag = TextureFilter::Linear;
    TextureFilter min = TextureFilter::Linear;
    bool mipmaps = true;
    TextureFilter mip = TextureFilter::Linear;
    TextureWrap wrap_u = TextureWrap::Repeat;
    TextureWrap wrap_v = TextureWrap::Repeat;
    // Anisotropic filtering. 0 (what every importer leaves): lambert's choice, up to 16x for
    // trilinear samplers where the device offers samplerAnisotropy, except on a CPU device
    // (render/gpu_textures.cpp says why). 1: off. Above 1: exactly this maxAnisotropy (clamped to
    // the device's limit) wherever the device offers samplerAnisotropy, CPU devices included:
    // what `lambert bench accuracy` measures the filter with.
    float anisotropy = 0.0f;
    bool operator==(const TextureSampler&) const = default;
};

struct TextureImage {
    std::string name;                          // for messages: the file and the image's index or uri
    std::shared_ptr<const RgbaImage> pixels;   // shared: scenes and the materials using it copy no pixels
};

struct Texture {
    uint32_t image = 0;  // index into Scene::images
    TextureSampler sampler;
    bool operator==(const Texture&) const = default;
};

// The index of `t` in `textures`, appended when no equal one is there: materials that use the
// same image with the same sampler share one texture (and one descriptor).
inline int32_t texture_index(std::vector<Texture>& textures, const Texture& t) {
    for (std::size_t i = 0; i < textures.size(); ++i)
        if (textures[i] == t) return static_cast<int32_t>(i);
    textures.push_back(t);
    return static_cast<int32_t>(textures.size() - 1);
}

// sRGB's decoding function (IEC 61966-2-1), 8-bit code to linear [0, 1]: what an _SRGB format
// applies before filtering. The shaders never evaluate it; the tests and references do.
inline double srgb_to_linear(double encoded) {
    return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

}  // namespace lambert
