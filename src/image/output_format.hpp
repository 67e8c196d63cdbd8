// What an output image file holds, chosen from its name: the format (by extension), the bit
// depth, an alpha channel and a depth channel. docs/cli.md#output-formats states the rules.
//
//   .png               8-bit RGB (as lambert always wrote), or RGBA with alpha
//   .png + bit depth 16  16-bit RGB or RGBA, from the float target (values clamped to [0, 1],
//                      then round(65535 v))
//   .exr               OpenEXR: half (bit depth 16, the default) or float (32) R, G, B and, with
//                      alpha, A (premultiplied, as OpenEXR defines it); with depth, Z (float
//                      distance along the view axis, --depth-channel); with normals, N.X, N.Y,
//                      N.Z (float unit world-space shading normal, --normal-channels); linear,
//                      unclamped values of the float target
//   "-"                standard output: PNG unless the format is named
//   no extension       (/dev/stdout, a FIFO, "out") PNG unless the format is named, as before
// Extensions are matched without regard to case; any other extension is refused.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "image/image.hpp"

namespace lambert {

// A name, format or combination that cannot be written; what() says which and why (a usage error).
class OutputFormatError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

enum class ImageFormat { png8, png16, exr_half, exr_float };

struct OutputSpec {
    ImageFormat format = ImageFormat::png8;
    bool alpha = false;  // RGBA: alpha 0 where nothing is drawn, the covered share with MSAA
    bool depth = false;  // EXR only: a Z channel
    bool srgb = false;   // 8-bit PNG only: values sRGB-encoded (rendered into an _SRGB target)
    bool normals = false;  // EXR only: N.X, N.Y, N.Z channels

    // Whether the frame must be rendered into the float target (everything but 8-bit PNG).
    bool needs_float() const { return format != ImageFormat::png8; }
    bool exr() const { return format == ImageFormat::exr_half || format == ImageFormat::exr_float; }
    bool operator==(const OutputSpec&) const = default;
};

// "PNG 8-bit RGB", "OpenEXR float RGBA + Z", ...
std::string describe(const OutputSpec& spec);

// The spec for output `name` (a path or name template; "-" is standard output). `format`:
// "png" or "exr" or empty (from the extension); a named format must agree with the name's
// extension. `bit_depth`: 0 for the format's default (PNG 8, EXR 16), else 8 or 16 for PNG, 16
// or 32 for EXR. `depth` and `normals`: only with EXR. Throws OutputFormatError naming the problem.
OutputSpec output_spec_for(const std::string& name, const std::string& format, unsigned bit_depth, bool alpha,
                           bool depth, bool normals = false);

// What one frame holds for writing: the 8-bit pixels (png8) or the float ones (every other
// format), for a Z channel one float per pixel (row-major, width per row), and for the normal
// channels four floats per pixel (x, y, z, unused).
struct FramePixels {
    ImageView8 rgba8;
    ImageViewF rgbaf;
    const float* depth = nullptr;
    const float* normals = nullptr;
    uint32_t width() const { return rgba8.data ? rgba8.width : rgbaf.width; }
    uint32_t height() const { return rgba8.data ? rgba8.height : rgbaf.height; }
};

}  // namespace lambert
