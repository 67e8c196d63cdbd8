// OpenEXR files through Debian's OpenEXR library: the linear, unclamped values of a float frame
// as half or float channels, and reading them back (for `lambert diff` and --ref).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "image/image.hpp"
#include "image/output_format.hpp"

namespace lambert {

// The whole file in memory (OpenEXR seeks back to write its offset table, so it cannot stream
// to a pipe): scan lines in increasing y (top row first, lambert's row order), ZIP compression
// (16 lines per block), channels R, G, B (half or float by spec.format), A with spec.alpha (the
// frame's alpha: premultiplied, as OpenEXR defines it), Z (float) with spec.depth and N.X, N.Y,
// N.Z (float) with spec.normals. `cancel`
// is polled between blocks of scan lines; nullopt when it asked to stop. Throws
// std::runtime_error with the library's message on failure. `pixels.rgbaf` must be set.
std::optional<std::vector<char>> encode_exr(const FramePixels& pixels, const OutputSpec& spec,
                                            const std::function<bool()>& cancel = {});

// Decodes an OpenEXR file held in `bytes` (`name` for messages) into RGBA floats: R, G, B and A
// where present (a missing A is 1, a missing colour channel 0; Y alone becomes grey). The data
// window must be at most `max_pixels` pixels (checked before anything is allocated). Throws
// std::runtime_error naming `name` and the reason.
RgbaImageF decode_exr(std::span<const uint8_t> bytes, const std::string& name, uint64_t max_pixels);

// Whether `bytes` start like an OpenEXR file.
bool is_exr(std::span<const uint8_t> bytes);

}  // namespace lambert
