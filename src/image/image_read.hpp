// Reading images to compare (`lambert diff`, `render --ref`): PNG (8- or 16-bit, any colour type)
// and OpenEXR, from untrusted files. Budgets are checked before anything large is allocated: the
// file's size before it is read, the image's size (from the PNG IHDR or the EXR header) before
// its pixels are.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "image/image.hpp"

namespace lambert {

struct ImageReadLimits {
    uint64_t max_bytes = uint64_t(1) << 30;   // 1 GiB: the file
    uint64_t max_pixels = uint64_t(1) << 25;  // 33.5 M pixels (e.g. 8192 x 4096): 512 MiB of float RGBA
    uint32_t max_side = uint32_t(1) << 16;    // widest or tallest image
};

// An image as its file stores it, in RGBA floats: an 8-bit sample v is v / 255, a 16-bit one
// v / 65535 (no gamma is applied, PNG's gAMA and sRGB chunks are ignored: lambert's values are
// linear), grey is copied to R, G and B, a missing alpha is 1; OpenEXR values as stored (a missing
// A is 1, Y alone is grey). PNG alpha is straight, OpenEXR's premultiplied: values are compared
// as stored.
struct DecodedImage {
    RgbaImageF pixels;
    std::string kind;  // "PNG 8-bit RGB", "PNG 16-bit RGBA", "OpenEXR", ...
};

// Throws ImageReadError naming `name` and the reason (not a PNG or EXR, truncated, corrupt,
// over a budget).
DecodedImage decode_image(std::span<const uint8_t> bytes, const std::string& name, const ImageReadLimits& limits = {});

// Reads the file (at most limits.max_bytes) and decodes it. Throws ImageReadError.
DecodedImage read_image(const std::filesystem::path& path, const ImageReadLimits& limits = {});

class ImageReadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace lambert
