// Where the reference camera's ray through a pixel meets draw 0's quad (math/raycast.hpp's unit
// quad under the draw's model matrix): the surface point the double-precision reference shades,
// for the tests that put one textured or coloured quad in front of the camera, and the error of
// a frame against such a reference.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <optional>

#include <glm/geometric.hpp>

#include "image/image.hpp"
#include "math/raycast.hpp"
#include "math/reference.hpp"
#include "math/reference_camera.hpp"
#include "scene/scene.hpp"

namespace lambert::test {

// nullopt off the quad. to_viewer follows the scene's viewer model (local: towards the eye;
// infinite: the camera's backward axis).
inline std::optional<SurfacePoint> quad_point(const Scene& s, Extent extent, double px, double py) {
    const Ray ray = reference_ray(s.camera, extent, px, py);
    const auto hit = intersect_quad(ray, s.draws.at(0).model);
    if (!hit) return std::nullopt;
    SurfacePoint p;
    p.position = ray.origin + hit->t * ray.direction;
    p.normal = hit->normal;
    p.to_viewer = s.lighting.viewer == ViewerModel::Infinite ? glm::normalize(s.camera.eye - s.camera.target)
                                                            : glm::normalize(s.camera.eye - p.position);
    return p;
}

// The largest per-channel difference, in 8-bit steps, between `img` and `expected(px, py)` (an
// optional linear colour at a pixel position) over the pixels whose (2 margin + 1)^2 neighbourhood
// of pixel centres lies on the quad and where `expected` gives a value; counts them in `compared`.
template <class Expected>
int quad_max_error(const RgbaImage& img, const Scene& s, Extent extent, int margin, int& compared,
                   const Expected& expected) {
    int worst = 0;
    compared = 0;
    for (int y = margin; y + margin < int(extent.height); ++y)
        for (int x = margin; x + margin < int(extent.width); ++x) {
            bool inside = true;
            for (int dy = -margin; dy <= margin && inside; ++dy)
                for (int dx = -margin; dx <= margin && inside; ++dx)
                    inside = quad_point(s, extent, x + dx + 0.5, y + dy + 0.5).has_value();
            if (!inside) continue;
            const std::optional<glm::dvec3> want = expected(x + 0.5, y + 0.5);
            if (!want) continue;
            for (int ch = 0; ch < 3; ++ch)
                worst = std::max(worst, std::abs(int(img.pixel(uint32_t(x), uint32_t(y))[ch]) - int(to_unorm8((*want)[ch]))));
            ++compared;
        }
    return worst;
}

}  // namespace lambert::test
