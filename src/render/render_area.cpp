#include "render/render_area.hpp"

#include <algorithm>
#include <cmath>

namespace lambert {

PixelRect join(const PixelRect& a, const PixelRect& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

namespace {

constexpr double kWiden = 2.0;  // pixels on every side

// [lo, hi) in pixels of [0, size), from the extreme projected coordinates.
void clip_span(double lo, double hi, uint32_t size, uint32_t& first, uint32_t& end) {
    lo = std::floor(lo - kWiden);
    hi = std::ceil(hi + kWiden);
    first = lo <= 0.0 ? 0u : lo >= double(size) ? size : uint32_t(lo);
    end = hi <= 0.0 ? 0u : hi >= double(size) ? size : uint32_t(hi);
}

}  // namespace

std::optional<PixelRect> covered_rect(const MeshBox& box, const glm::dmat4& clip_from_model, VkExtent2D extent) {
    if (!beyond_near_plane(box, clip_from_model)) return std::nullopt;  // empty boxes and NaNs included
    double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec4 p((corner & 1) ? box.hi.x : box.lo.x, (corner & 2) ? box.hi.y : box.lo.y,
                           (corner & 4) ? box.hi.z : box.lo.z, 1.0);
        const glm::dvec4 c = clip_from_model * p;
        if (!(c.w > 0.0)) return std::nullopt;
        // The viewport transform of the whole image: framebuffer x = (x / w + 1) * width / 2.
        const double x = (c.x / c.w + 1.0) * 0.5 * extent.width;
        const double y = (c.y / c.w + 1.0) * 0.5 * extent.height;
        if (!std::isfinite(x) || !std::isfinite(y)) return std::nullopt;
        lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x);
        lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
    }
    PixelRect r;
    clip_span(lo_x, hi_x, extent.width, r.x0, r.x1);
    clip_span(lo_y, hi_y, extent.height, r.y0, r.y1);
    if (r.empty()) return PixelRect{};  // wholly beside the image
    return r;
}

}  // namespace lambert
