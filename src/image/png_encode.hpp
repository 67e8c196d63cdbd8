// The PNG byte stream of a frame: 8-bit RGB (alpha dropped: lambert's opaque frames) straight
// from an RGBA view, or any rows of 8- or 16-bit RGB or RGBA that a caller converts (16-bit
// PNGs, transparent RGBA);
// filter type 2 (Up) on every row, one zlib stream compressed by ISA-L's igzip at level 1, cut
// into IDAT chunks of at most 1 MiB. libpng has no way to take pre-compressed data, and its
// zlib path costs ~9x igzip's time at 1080p (docs/performance.md), so the container is
// written here; reading stays with libpng (png_io.hpp), which checks every CRC and the
// Adler-32 on the way in.
#pragma once

#include <cstdio>
#include <functional>
#include <stdexcept>

#include "image/image.hpp"

namespace lambert {

class PngEncodeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class EncodeOutcome { complete, cancelled };

// Writes the whole PNG to `out` (nothing before or after it). `cancel`, when given, is polled
// every 64 rows; when it returns true the encoder stops and returns `cancelled`, leaving a
// truncated stream in `out` for the caller to discard. Throws PngEncodeError with the reason
// (the errno text of a failed write, or the compressor's error code); `image` must be non-empty
// and at most 2^31 - 1 pixels in either direction (the PNG limit).
EncodeOutcome encode_png(std::FILE* out, const ImageView8& image, const std::function<bool()>& cancel = {});

// Rows made on demand: `row(y, dst)` writes row y's samples, width * channels of them, each one
// byte (bit_depth 8) or two bytes big-endian (bit_depth 16, PNG's byte order). Rows are asked
// for in order, once each. Filtered with Up and compressed like encode_png, with the same
// cancel and error contract.
struct PngRows {
    uint32_t width = 0;
    uint32_t height = 0;
    uint8_t bit_depth = 8;  // 8 or 16
    uint8_t channels = 3;   // 3 (RGB) or 4 (RGBA, straight alpha as PNG defines it)
    std::function<void(uint32_t y, uint8_t* dst)> row;
};
EncodeOutcome encode_png_rows(std::FILE* out, const PngRows& rows, const std::function<bool()>& cancel = {});

}  // namespace lambert
