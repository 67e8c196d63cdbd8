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

// A camera looking at the bounds' centre from `direction` (from the target towards the eye),
// far enough that the bounding sphere fits the vertical and horizontal field of view for
// `aspect`, with near/far planes hugging the sphere.
Camera fit_camera(const Bounds& bounds, glm::dvec3 direction, glm::dvec3 up, double fov_y_degrees, double aspect);

}  // namespace lambert
