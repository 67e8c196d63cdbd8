// Decoding a PNG held in memory with libpng, from untrusted bytes: the one libpng decoder behind
// the reference-image reader (image/image_read.hpp, 8- and 16-bit kept) and the texture decoder
// (image/texture_decode.hpp, 16-bit scaled to 8).
#pragma once

#include <cstdint>
#include <memory>
#include <span>

namespace lambert {

// The decoded pixels: RGBA, rows tightly packed, `bytes_per_sample` bytes per channel (16-bit
// samples big-endian, as PNG stores them). Palette and grey are expanded to RGB, a grey of fewer
// than 8 bits to 8, tRNS to alpha, a missing alpha set to opaque; interlaced images deinterlaced.
struct PngPixels {
    std::unique_ptr<uint8_t[]> data;
    uint32_t width = 0, height = 0;
    int bytes_per_sample = 1;
    int file_depth = 8;      // bit depth the file stores (1, 2, 4, 8 or 16)
    bool grey = false;       // the file's colour type has no colour
    bool alpha = false;      // the file has an alpha channel or a tRNS chunk
};

// Asked with the IHDR's size before any pixel memory exists: false refuses the image, with the
// reason in `why` (NUL-terminated, at most 159 characters).
using PngSizeCheck = bool (*)(const void* context, uint32_t width, uint32_t height, char (&why)[160]);

// Decodes `bytes`. keep_16bit: 16-bit samples stay 16-bit (bytes_per_sample 2); otherwise they are
// scaled to 8 with rounding (v * 255 / 65535) and every image comes out with 1 byte per sample.
// Ancillary chunks are bounded (1,000 kept, 16 MiB each). Returns false with `error` set
// (libpng's message, "the file ends early (truncated)", or the check's reason) and nothing
// allocated; never throws.
bool decode_png(std::span<const uint8_t> bytes, bool keep_16bit, PngSizeCheck check, const void* context, PngPixels& out,
                char (&error)[160]);

}  // namespace lambert
