// The PNG byte stream of a frame: 8-bit RGB (alpha dropped: lambert's frames are opaque),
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

}  // namespace lambert
