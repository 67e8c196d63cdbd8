// World-space bounds of a scene and a camera that frames them.
#pragma once

#include <optional>

#include <glm/vec3.hpp>

#include "scene/scene.hpp"

namespace lambert {

struct Bounds {
    glm::dvec3 lo, hi;
    glm::dvec3 centre() const { return 0.5 * (lo + hi); }
};

// Axis-aligned box around every drawn vertex (transformed in double); nullopt with no draws.
std::optional<Bounds> world_bounds(const Scene& scene);

// The near plane for an eye looking along `forward`: 0.99 of the depth of the box's nearest
// corner (the farthest out that clips nothing of it), at least 1e-5 of the distance to the far
// side of the box (an eye inside or next to the box), and positive.
double near_plane_for(const Bounds& bounds, glm::dvec3 eye, glm::dvec3 forward);

// A camera looking at the bounds' centre from `direction` (from the target towards the eye),
// far enough that the box fits the vertical and horizontal field of view for `aspect`, with an
// infinite far plane and the near plane of near_plane_for.
Camera fit_camera(const Bounds& bounds, glm::dvec3 direction, glm::dvec3 up, double fov_y_degrees, double aspect);

}  // namespace lambert
