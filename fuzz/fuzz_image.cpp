// libFuzzer target: the image readers of `lambert diff` and `render --ref` (PNG through libpng,
// OpenEXR through Debian's OpenEXR library, image/image_read.hpp) and the texture decoder of the
// model importers (PNG through libpng, JPEG through libjpeg-turbo, image/texture_decode.hpp),
// straight from memory. An input must decode or be refused with ImageReadError within the
// budgets; anything else (a crash, a sanitizer report, another exception, a timeout, more memory
// than the run allows) is a finding. The budgets are smaller than the CLI's so that a hostile
// header cannot make a run slow.
#include <cstddef>
#include <cstdint>
#include <span>

#include "image/image_read.hpp"
#include "image/texture_decode.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    const std::span<const uint8_t> bytes(data, size);
    lambert::ImageReadLimits limits;
    limits.max_pixels = uint64_t(1) << 22;  // 4 M pixels: 64 MiB of float RGBA at most
    limits.max_side = 1u << 14;
    try {
        lambert::decode_image(bytes, "fuzz input", limits);
    } catch (const lambert::ImageReadError&) {
    }
    lambert::TextureLimits texture;
    texture.max_pixels = uint64_t(1) << 22;  // 16 MiB of RGBA8 at most
    texture.max_side = 1u << 13;
    try {
        lambert::decode_texture(bytes, "fuzz input", texture);
    } catch (const lambert::ImageReadError&) {
    }
    return 0;
}
