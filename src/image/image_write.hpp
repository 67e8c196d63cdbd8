// Writing one frame in the format its OutputSpec names (image/output_format.hpp): 8-bit PNG
// (write_png, byte for byte as before), 8-bit RGBA PNG, 16-bit PNG, OpenEXR. A path "-" is
// standard output (io/standard_output.hpp).
#pragma once

#include <filesystem>
#include <cstdint>
#include <functional>
#include <vector>

#include "image/output_format.hpp"

namespace lambert {

// Files: the contract of write_png (atomic, an existing non-regular file refused, `cancel`
// polled between rows or blocks and before the rename: WriteCancelled, nothing left; other
// failures ImageFileError naming the path). Standard output: the bytes are written as they are
// made; a failure or cancel midway leaves a truncated stream, reported the same way.
//
// Pixel conversions: png8 writes rgba8 as it is (RGB, or RGBA with straight alpha: colour
// divided by alpha, rounded, at most 255; 0 where alpha is 0). png16 writes
// round(65535 * clamp(v, 0, 1)) of rgbaf, colour divided by alpha first when there is alpha.
// OpenEXR keeps rgbaf as it is (premultiplied, as its convention is).
void write_image(const std::filesystem::path& path, const FramePixels& pixels, const OutputSpec& spec,
                 const std::function<bool()>& cancel = {});

// The bytes write_image would write for `pixels` (a whole file, in memory). Throws ImageFileError.
std::vector<uint8_t> encode_image(const FramePixels& pixels, const OutputSpec& spec);

// round(65535 * clamp(v, 0, 1)); NaN is 0.
uint16_t to_unorm16(float v);

}  // namespace lambert
