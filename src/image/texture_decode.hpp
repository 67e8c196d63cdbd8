// Decoding texture images (PNG through libpng, JPEG through libjpeg-turbo) from untrusted bytes
// into 8-bit RGBA, as the file stores them (sRGB-encoded for colour textures: no conversion is
// made here). The budgets are checked on the header, before any pixel memory is allocated: an
// image that claims more than TextureLimits allows is refused however small its file is.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "image/image.hpp"
#include "image/image_read.hpp"

namespace lambert {

struct TextureLimits {
    uint32_t max_side = 8192;                  // widest or tallest image
    uint64_t max_pixels = uint64_t(1) << 24;   // 16.7 M pixels: 64 MiB of RGBA8 before mipmaps
};

enum class TextureCodec { Png, Jpeg, Unknown };

// The codec of `bytes` by its signature (not by a file name or a MIME type).
TextureCodec texture_codec(std::span<const uint8_t> bytes);

// Decodes a PNG (any bit depth and colour type: palette and grey expanded, 16-bit scaled to 8 with
// rounding, a missing alpha set to 255) or a baseline or progressive JPEG (grey or YCbCr; CMYK is
// refused). Throws ImageReadError naming `name` and the reason: not a PNG or JPEG, truncated,
// corrupt, or over a budget ("claims 65535x65535 pixels, more than ...").
RgbaImage decode_texture(std::span<const uint8_t> bytes, const std::string& name, const TextureLimits& limits = {});

}  // namespace lambert
