// Camera maths in double, shared by the renderer (which converts to float last) and the CPU
// reference (which ray-casts through the very same pixels).
//
// Conventions: right-handed world, +Y up by default; Vulkan clip space (y down, depth 0..1) with
// reverse-Z: depth 1 at the near plane, 0 at the far plane (0 at infinity when z_far is
// infinite), compared with GREATER into a float depth buffer cleared to 0 (docs/math.md).
// Rendering is camera-relative: the GPU gets view_rotation-projection and model matrices that
// have the eye position already subtracted in double, so large world coordinates cancel before
// anything becomes float.
#pragma once

#include <cstdint>
#include <limits>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace lambert {

struct Camera {
    glm::dvec3 eye{0.0, 0.0, 5.0};
    glm::dvec3 target{0.0, 0.0, 0.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    double fov_y_degrees = 45.0;  // vertical field of view
    double z_near = 0.1;
    // +infinity (the default): an infinite far plane, nothing beyond the near plane is clipped.
    double z_far = std::numeric_limits<double>::infinity();
};

// How eye distance maps to depth. lambert renders with Reverse; Conventional (0 at near, 1 at
// far, LESS, cleared to 1) is the mapping it used before, kept for the depth measurements of the
// stability suite (src/analysis/depth_precision.hpp).
enum class DepthMapping { Reverse, Conventional };

struct Extent {
    uint32_t width = 0;
    uint32_t height = 0;
    double aspect() const { return double(width) / double(height); }
};

// Rotation-only view (world directions -> eye space); the eye translation lives in camera_relative().
glm::dmat4 view_rotation(const Camera& cam);
// Perspective projection into Vulkan clip space (y flipped, depth 0..1 as `mapping` says). Its
// x, y and w rows do not depend on the mapping or the planes: only which fragment wins does.
// The distance along the view axis (eye space -z) of a point whose reverse-Z depth is `depth`
// (DepthMapping::Reverse): z = n / (depth (1 - n/f) + n/f), so 1 gives the near plane, 0 the far
// plane, +infinity with an infinite far plane.
double view_distance(const Camera& cam, double depth);

glm::dmat4 projection(const Camera& cam, double aspect, DepthMapping mapping = DepthMapping::Reverse);
// T(-eye) * model: the model matrix the GPU receives.
glm::dmat4 camera_relative(const Camera& cam, const glm::dmat4& model);

// The camera turned about the line through its target along `up` by `angle_radians`
// (right-handed): a turntable. Eye distance, target, up and lens are unchanged.
Camera turntable(const Camera& cam, double angle_radians);

struct Ray {
    glm::dvec3 origin;     // world space
    glm::dvec3 direction;  // world space, unit length
};
// The ray through the point (px, py) of the framebuffer, in pixels (pixel centres at +0.5).
// From the lens alone: the depth mapping and the planes play no part.
Ray pixel_ray(const Camera& cam, Extent extent, double px, double py);

}  // namespace lambert
