// Errors of a rendered frame against the reference image, in 8-bit units (|rendered - expected|
// per channel, RGB; alpha is ignored).
#pragma once

#include <cstdint>

#include "bench/accuracy_reference.hpp"
#include "image/image.hpp"

namespace lambert::bench {

struct PixelErrors {
    uint32_t interior_pixels = 0;
    uint32_t edge_pixels = 0;
    int interior_max = 0;       // largest channel error over interior pixels
    double interior_rms = 0.0;  // over the 3 channels of every interior pixel
    double interior_mean = 0.0; // mean |error| over the 3 channels of every interior pixel
    int edge_max = 0;
    double edge_rms = 0.0;
    int background_max = 0;     // over background pixels (something drawn where nothing is)
    // Share of interior + edge pixels whose largest channel error exceeds 1.
    double share_over_1 = 0.0;
};

// Errors of a frame read back from a float colour target (FrameImages with
// ColorPrecision::Float32), in linear units (|rendered - expected| per channel, RGB, against the
// reference before rounding): what the 8-bit frame hides below 1/510. The rendered values are
// clamped to [0, 1] first, as an 8-bit target stores them. NaN counts as an error of 1.
struct LinearErrors {
    double interior_max = 0.0;
    double interior_rms = 0.0;
    double edge_rms = 0.0;
};

// `frame` must have the reference's extent (std::invalid_argument otherwise).
PixelErrors compare(const ReferenceImage& reference, const ImageView8& frame);
LinearErrors compare_linear(const ReferenceImage& reference, const ImageViewF& frame);

}  // namespace lambert::bench
