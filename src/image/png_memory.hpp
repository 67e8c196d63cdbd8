// Reading a PNG held in memory with libpng: the source and the read callback of
// image/png_decode.cpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>

#include <png.h>

namespace lambert {

// The bytes of a PNG and how far libpng has read them.
struct PngMemorySource {
    std::span<const uint8_t> bytes;
    std::size_t pos = 0;
};

// libpng read callback (png_set_read_fn with a PngMemorySource as its io pointer): copies the
// next `n` bytes, or raises png_error "the file ends early (truncated)" when fewer are left.
inline void png_read_from_memory(png_structp png, png_bytep out, png_size_t n) {
    auto* r = static_cast<PngMemorySource*>(png_get_io_ptr(png));
    if (r->pos > r->bytes.size() || n > r->bytes.size() - r->pos) png_error(png, "the file ends early (truncated)");
    std::memcpy(out, r->bytes.data() + r->pos, n);
    r->pos += n;
}

}  // namespace lambert
