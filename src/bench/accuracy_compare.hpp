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
    int edge_max = 0;
    double edge_rms = 0.0;
    int background_max = 0;     // over background pixels (something drawn where nothing is)
    // Share of interior + edge pixels whose largest channel error exceeds 1.
    double share_over_1 = 0.0;
};

// `frame` must have the reference's extent (std::invalid_argument otherwise).
PixelErrors compare(const ReferenceImage& reference, const ImageView8& frame);

}  // namespace lambert::bench
