// The camera and clip-space helpers of the tests that check conservative screen-space bounds
// (frustum culling, the render area): a camera at the origin looking down -Z with a 45 degree
// vertical field of view, near 0.1 and far 50, and the clip matrix lambert's renderer would use
// for a model matrix (projection x view rotation x camera-relative model, as in math/camera.hpp).
#pragma once

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

#include "math/camera.hpp"

namespace lambert::test {

inline Camera forward_camera() {
    Camera c;
    c.eye = glm::dvec3(0.0);
    c.target = glm::dvec3(0.0, 0.0, -1.0);
    c.fov_y_degrees = 45.0;
    c.z_near = 0.1;
    c.z_far = 50.0;
    return c;
}

inline glm::dmat4 clip_of(const Camera& c, const glm::dmat4& model, Extent e) {
    return projection(c, e.aspect()) * view_rotation(c) * camera_relative(c, model);
}

// A translation by `p` after a uniform scale.
inline glm::dmat4 at(glm::dvec3 p, double scale = 1.0) {
    return glm::scale(glm::translate(glm::dmat4(1.0), p), glm::dvec3(scale));
}

}  // namespace lambert::test
