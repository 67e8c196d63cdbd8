// OrbitCamera: the viewer's mouse-driven camera, pure maths (no window system), in double.
// It orbits a target at a distance: yaw about the world up axis, pitch clamped short of the
// poles; pan moves the target in the view plane; zoom scales the distance.
#pragma once

#include "math/camera.hpp"

namespace lambert {

class OrbitCamera {
public:
    OrbitCamera() = default;
    // Starts from `initial` (its eye, target, up, field of view and planes); reset() returns here.
    explicit OrbitCamera(const Camera& initial);

    void orbit(double dx_radians, double dy_radians);
    void pan(double dx, double dy);  // in units of the current distance
    void zoom(double factor);        // distance *= factor, factor > 0
    void reset() { *this = OrbitCamera(initial_); }

    Camera camera() const;

private:
    Camera initial_;
    glm::dvec3 target_{0.0};
    glm::dvec3 up_{0.0, 1.0, 0.0};
    double distance_ = 5.0;
    double yaw_ = 0.0;    // about up_
    double pitch_ = 0.0;  // elevation above the plane perpendicular to up_
    double near_ratio_ = 0.02, far_ratio_ = 20.0;  // planes as multiples of the initial distance
    bool moved_ = false;  // until the first move, camera() is `initial_` bit for bit (same pixels as render)
};

}  // namespace lambert
