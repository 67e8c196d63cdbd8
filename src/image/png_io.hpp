// PNG files: written by png_encode (ISA-L igzip), read by libpng.
#pragma once

#include <filesystem>
#include <functional>
#include <stdexcept>

#include "image/image.hpp"

namespace lambert {

class ImageFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Thrown by write_png when its `cancel` callback asked it to stop. The temporary file is gone
// and `path` is as it was.
class WriteCancelled : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Writes an 8-bit RGB PNG (alpha dropped: lambert's frames are opaque) with fast settings
// (Up filter, igzip level 1; see png_encode.hpp). Atomic (io/atomic_file.hpp): the data goes to
// an unnamed file in the same folder that takes the name `path` only when complete, so a
// failure never leaves a partial file; a replaced file keeps its permission bits.
// `path` may be a new name or an existing regular file; any other existing file (a device such
// as /dev/full, a FIFO, a folder) is refused before anything is written, because the rename
// would replace the device node or FIFO itself.
// `cancel`, when given, is polled between rows and once more just before the rename; when it
// returns true the temporary file is removed and WriteCancelled is thrown. It must not throw.
// Throws ImageFileError naming the path and the reason.
void write_png(const std::filesystem::path& path, const ImageView8& image, const std::function<bool()>& cancel = {});

// Reads any PNG as 8-bit RGBA. Throws ImageFileError naming the path and the reason.
RgbaImage read_png(const std::filesystem::path& path);

}  // namespace lambert
