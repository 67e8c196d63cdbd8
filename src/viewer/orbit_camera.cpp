#include "viewer/orbit_camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace lambert {
namespace {

// An orthonormal basis with `up` as its y axis: x and z span the orbit plane.
void basis(const glm::dvec3& up, glm::dvec3& x, glm::dvec3& z) {
    const glm::dvec3 helper = std::abs(up.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
    x = glm::normalize(glm::cross(up, helper));
    z = glm::cross(x, up);
}

}  // namespace

OrbitCamera::OrbitCamera(const Camera& initial) : initial_(initial) {
    up_ = glm::normalize(initial.up);
    target_ = initial.target;
    const glm::dvec3 offset = initial.eye - initial.target;
    distance_ = glm::length(offset);
    glm::dvec3 x, z;
    basis(up_, x, z);
    const glm::dvec3 dir = offset / distance_;
    pitch_ = std::asin(std::clamp(glm::dot(dir, up_), -1.0, 1.0));
    yaw_ = std::atan2(glm::dot(dir, x), glm::dot(dir, z));
    near_ratio_ = initial.z_near / distance_;
    far_ratio_ = initial.z_far / distance_;
}

void OrbitCamera::orbit(double dx, double dy) {
    const double limit = 0.5 * std::numbers::pi - 1e-3;
    moved_ = true;
    yaw_ -= dx;
    pitch_ = std::clamp(pitch_ + dy, -limit, limit);
}

void OrbitCamera::pan(double dx, double dy) {
    const Camera c = camera();
    const glm::dvec3 forward = glm::normalize(c.target - c.eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, up_));
    const glm::dvec3 true_up = glm::cross(right, forward);
    moved_ = true;
    target_ += (-dx * right + dy * true_up) * distance_;
}

void OrbitCamera::zoom(double factor) {
    if (!(factor > 0.0) || !std::isfinite(factor)) return;
    moved_ = true;
    distance_ = std::clamp(distance_ * factor, 1e-12, 1e12);
}

Camera OrbitCamera::camera() const {
    if (!moved_) return initial_;
    glm::dvec3 x, z;
    basis(up_, x, z);
    const glm::dvec3 dir = std::cos(pitch_) * (std::sin(yaw_) * x + std::cos(yaw_) * z) + std::sin(pitch_) * up_;
    Camera c = initial_;
    c.target = target_;
    c.eye = target_ + distance_ * dir;
    c.up = up_;
    // Keep the planes' ratio to the distance, so zooming neither clips nor loses depth precision.
    c.z_near = near_ratio_ * distance_;
    c.z_far = far_ratio_ * distance_;
    return c;
}

}  // namespace lambert
