// Comparing an image with a reference (`lambert diff`, `render --ref`), the way Filament's
// renderdiff and most regression suites do: per pixel, the largest difference over its four
// channels (R, G, B, A as stored, docs/reference-images.md); a pixel is "off" when that exceeds
// the threshold; the images match when the share of off pixels is at most the allowed share.
#pragma once

#include <cstdint>
#include <string>

#include "image/image.hpp"

namespace lambert {

struct CompareOptions {
    // Largest allowed channel difference, in 8-bit steps (1 = 1/255 of the [0, 1] range); a
    // fraction is allowed (0.01 is 0.01/255 in linear units, for float images). >= 0.
    double threshold = 1.0;
    // Percentage of pixels (0 to 100) that may exceed the threshold.
    double allowed_percent = 0.0;
};

struct CompareResult {
    bool same_size = true;
    uint32_t width = 0, height = 0;          // of the image
    uint32_t ref_width = 0, ref_height = 0;  // of the reference
    uint64_t pixels = 0;
    uint64_t off = 0;           // pixels whose largest channel difference exceeds the threshold (or is NaN)
    double max_steps = 0.0;     // largest channel difference, in 8-bit steps (infinity for a NaN or inf mismatch)
    uint32_t max_x = 0, max_y = 0;
    bool passed = false;
    double off_percent() const { return pixels ? 100.0 * double(off) / double(pixels) : 0.0; }
};

CompareResult compare_images(const ImageViewF& image, const ImageViewF& reference, const CompareOptions& options);

// The result in a line: "matches: ..." or "differs: ...", with the largest difference (8-bit
// steps and linear units, and where), the off pixels and the limits.
std::string describe(const CompareResult& result, const CompareOptions& options);

// The diff image (same size as both; a size mismatch has none): every pixel of the reference as
// dim grey (a quarter of its luminance), and every off pixel in red, brighter the larger its
// difference (from 128 at just above the threshold to 255 at 32 steps and more). Opaque RGBA.
RgbaImage diff_image(const ImageViewF& image, const ImageViewF& reference, const CompareOptions& options);

}  // namespace lambert
