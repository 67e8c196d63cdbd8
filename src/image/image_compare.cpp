#include "image/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lambert {
namespace {

// A tolerance far below any step an 8- or 16-bit file can show, so that a difference of exactly
// `threshold` steps computed from k/255 values is not off by a rounding of the division.
constexpr double kSlack = 1e-6;

// The largest channel difference of one pixel in 8-bit steps; NaN when any channel is NaN on one
// side only or differs in infinity.
double pixel_steps(const float* a, const float* b) {
    double worst = 0.0;
    for (int c = 0; c < 4; ++c) {
        if (a[c] == b[c]) continue;  // equal values, infinities included
        const double d = std::abs(double(a[c]) - double(b[c])) * 255.0;
        if (!std::isfinite(d)) return std::nan("");
        worst = std::max(worst, d);
    }
    return worst;
}

}  // namespace

CompareResult compare_images(const ImageViewF& image, const ImageViewF& reference, const CompareOptions& o) {
    CompareResult r;
    r.width = image.width;
    r.height = image.height;
    r.ref_width = reference.width;
    r.ref_height = reference.height;
    r.same_size = image.width == reference.width && image.height == reference.height;
    if (!r.same_size) return r;
    r.pixels = uint64_t(image.width) * image.height;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) {
            const double d = pixel_steps(image.pixel(x, y), reference.pixel(x, y));
            const bool nan = std::isnan(d);
            if (nan || d > o.threshold + kSlack) ++r.off;
            const double shown = nan ? HUGE_VAL : d;  // a NaN against a number counts as infinitely far
            if (shown > r.max_steps) {
                r.max_steps = shown;
                r.max_x = x;
                r.max_y = y;
            }
        }
    r.passed = r.off_percent() <= o.allowed_percent;
    return r;
}

std::string describe(const CompareResult& r, const CompareOptions& o) {
    char buf[512];
    if (!r.same_size) {
        std::snprintf(buf, sizeof buf, "differs: the image is %ux%u, the reference %ux%u", r.width, r.height,
                      r.ref_width, r.ref_height);
        return buf;
    }
    std::snprintf(buf, sizeof buf,
                  "%s: largest channel difference %.4g steps of 1/255 (%.3g) at (%u, %u); %llu of %llu pixels (%.4g %%) "
                  "above the threshold of %g steps, %g %% allowed",
                  r.passed ? "matches" : "differs", r.max_steps, r.max_steps / 255.0, r.max_x, r.max_y,
                  static_cast<unsigned long long>(r.off), static_cast<unsigned long long>(r.pixels), r.off_percent(),
                  o.threshold, o.allowed_percent);
    return buf;
}

RgbaImage diff_image(const ImageViewF& image, const ImageViewF& reference, const CompareOptions& o) {
    RgbaImage out;
    if (image.width != reference.width || image.height != reference.height) return out;
    out.width = image.width;
    out.height = image.height;
    out.pixels.resize(4 * std::size_t(out.width) * out.height);
    for (uint32_t y = 0; y < out.height; ++y)
        for (uint32_t x = 0; x < out.width; ++x) {
            const float* ref = reference.pixel(x, y);
            uint8_t* p = out.pixels.data() + 4 * (std::size_t(y) * out.width + x);
            const double d = pixel_steps(image.pixel(x, y), ref);
            if (std::isnan(d) || d > o.threshold + kSlack) {
                const double t = std::isnan(d) ? 1.0 : std::clamp((d - o.threshold) / 32.0, 0.0, 1.0);
                p[0] = uint8_t(std::lround(128.0 + 127.0 * t));
                p[1] = p[2] = 0;
            } else {
                const double lum = 0.2126 * ref[0] + 0.7152 * ref[1] + 0.0722 * ref[2];
                const auto g = uint8_t(std::lround(std::clamp(lum, 0.0, 1.0) * 63.75));
                p[0] = p[1] = p[2] = g;
            }
            p[3] = 255;
        }
    return out;
}

}  // namespace lambert
