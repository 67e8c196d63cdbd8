#include "math/reference_camera.hpp"

#include <cmath>
#include <numbers>

namespace lambert {
namespace {

// Plain vector arithmetic written out here, so that nothing of the renderer's camera path
// (glm::lookAt, glm::perspective, the inverse of their product) enters the reference.
glm::dvec3 cross(const glm::dvec3& a, const glm::dvec3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

glm::dvec3 unit(const glm::dvec3& v) {
    const double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    return v / len;
}

}  // namespace

Ray reference_ray(const Camera& cam, Extent extent, double px, double py) {
    const glm::dvec3 forward = unit(cam.target - cam.eye);
    const glm::dvec3 right = unit(cross(forward, cam.up));
    const glm::dvec3 true_up = cross(right, forward);
    const double half_height = std::tan(cam.fov_y_degrees * std::numbers::pi / 360.0);
    const double half_width = half_height * double(extent.width) / double(extent.height);
    const double x = 2.0 * px / double(extent.width) - 1.0;
    const double y = 2.0 * py / double(extent.height) - 1.0;
    return Ray{cam.eye, unit(forward + (x * half_width) * right - (y * half_height) * true_up)};
}

}  // namespace lambert
