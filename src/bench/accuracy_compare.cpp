#include "bench/accuracy_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace lambert::bench {

PixelErrors compare(const ReferenceImage& reference, const ImageView8& frame) {
    if (frame.width != reference.extent.width || frame.height != reference.extent.height)
        throw std::invalid_argument("compare: the frame and the reference differ in size");
    PixelErrors e;
    double sum2_interior = 0.0, sum2_edge = 0.0, sum_interior = 0.0;
    uint32_t over_1 = 0;
    for (uint32_t y = 0; y < frame.height; ++y)
        for (uint32_t x = 0; x < frame.width; ++x) {
            const std::size_t i = reference.index(x, y);
            const uint8_t* got = frame.pixel(x, y);
            int worst = 0;
            double sum2 = 0.0, sum = 0.0;
            for (std::size_t c = 0; c < 3; ++c) {
                const int err = std::abs(int(got[c]) - int(reference.rgb[3 * i + c]));
                worst = std::max(worst, err);
                sum2 += double(err) * err;
                sum += err;
            }
            switch (reference.cls[i]) {
                case PixelClass::Background: e.background_max = std::max(e.background_max, worst); continue;
                case PixelClass::Interior:
                    ++e.interior_pixels;
                    e.interior_max = std::max(e.interior_max, worst);
                    sum2_interior += sum2;
                    sum_interior += sum;
                    break;
                case PixelClass::Edge:
                    ++e.edge_pixels;
                    e.edge_max = std::max(e.edge_max, worst);
                    sum2_edge += sum2;
                    break;
            }
            if (worst > 1) ++over_1;
        }
    e.interior_rms = e.interior_pixels ? std::sqrt(sum2_interior / (3.0 * e.interior_pixels)) : 0.0;
    e.interior_mean = e.interior_pixels ? sum_interior / (3.0 * e.interior_pixels) : 0.0;
    e.edge_rms = e.edge_pixels ? std::sqrt(sum2_edge / (3.0 * e.edge_pixels)) : 0.0;
    const uint32_t covered = e.interior_pixels + e.edge_pixels;
    e.share_over_1 = covered ? double(over_1) / covered : 0.0;
    return e;
}

LinearErrors compare_linear(const ReferenceImage& reference, const ImageViewF& frame) {
    if (frame.width != reference.extent.width || frame.height != reference.extent.height)
        throw std::invalid_argument("compare_linear: the frame and the reference differ in size");
    LinearErrors e;
    double sum2_interior = 0.0, sum2_edge = 0.0;
    std::size_t interior = 0, edge = 0;
    for (uint32_t y = 0; y < frame.height; ++y)
        for (uint32_t x = 0; x < frame.width; ++x) {
            const std::size_t i = reference.index(x, y);
            if (reference.cls[i] == PixelClass::Background) continue;
            const float* got = frame.pixel(x, y);
            double sum2 = 0.0, worst = 0.0;
            for (std::size_t c = 0; c < 3; ++c) {
                const double v = std::isnan(got[c]) ? 2.0 : std::clamp(double(got[c]), 0.0, 1.0);
                const double err = std::min(1.0, std::abs(v - reference.linear[3 * i + c]));
                worst = std::max(worst, err);
                sum2 += err * err;
            }
            if (reference.cls[i] == PixelClass::Interior) {
                ++interior;
                sum2_interior += sum2;
                e.interior_max = std::max(e.interior_max, worst);
            } else {
                ++edge;
                sum2_edge += sum2;
            }
        }
    e.interior_rms = interior ? std::sqrt(sum2_interior / (3.0 * double(interior))) : 0.0;
    e.edge_rms = edge ? std::sqrt(sum2_edge / (3.0 * double(edge))) : 0.0;
    return e;
}

}  // namespace lambert::bench
