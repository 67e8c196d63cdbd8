// Where the reference camera's ray through a pixel meets draw 0's quad (math/raycast.hpp's unit
// quad under the draw's model matrix): the surface point the double-precision reference shades,
// for the tests that put one textured or coloured quad in front of the camera.
#pragma once

#include <optional>

#include <glm/geometric.hpp>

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

}  // namespace lambert::test
