// Analytic ray casting of the procedural shapes, in double: the independent geometric reference
// that rendered pixels are checked against (no tessellation, exact normals by M^-T).
#pragma once

#include <optional>

#include <glm/mat4x4.hpp>

#include "math/camera.hpp"

namespace lambert {

struct RayHit {
    double t = 0.0;           // distance along the (unit) ray direction
    glm::dvec3 normal{0.0};   // unit world-space normal, facing the ray origin's side for quads
    bool front = true;        // false when the ray hits the back of a one-sided quad
    int face = 0;             // box: the face hit, 0..5 for -X, +X, -Y, +Y, -Z, +Z; else 0
};

// `model` maps the unit shape into the world. All maths in double; the normal is
// normalize(A^-T n) with A the upper-left 3x3 of `model`.
std::optional<RayHit> intersect_ellipsoid(const Ray& ray, const glm::dmat4& model);  // unit sphere
std::optional<RayHit> intersect_quad(const Ray& ray, const glm::dmat4& model);       // [-1,1]^2 at z=0, n=+Z
// The solid cube [-1,1]^3 (a cuboid, or a parallelepiped under shear), seen from outside: the
// nearest entry point with the outward normal of the face it lies on. A ray starting inside
// misses (the renderer culls back faces).
std::optional<RayHit> intersect_box(const Ray& ray, const glm::dmat4& model);

}  // namespace lambert
