// PNG files through libpng.
#pragma once

#include <filesystem>
#include <stdexcept>

#include "image/image.hpp"

namespace lambert {

class ImageFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Writes an 8-bit RGB PNG (alpha dropped: lambert's frames are opaque) with fast settings
// (zlib level 1, SUB filter). Atomic: the data goes to a temporary file in the same folder that
// is renamed over `path` only when complete, so a failure never leaves a partial file.
// Throws ImageFileError naming the path and the reason.
void write_png(const std::filesystem::path& path, const ImageView8& image);

// Reads any PNG as 8-bit RGBA. Throws ImageFileError naming the path and the reason.
RgbaImage read_png(const std::filesystem::path& path);

}  // namespace lambert
