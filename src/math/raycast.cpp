#include "math/raycast.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace lambert {
namespace {

struct ObjectRay {
    glm::dvec3 o, d;  // object space; d is not unit
};

ObjectRay to_object(const Ray& ray, const glm::dmat4& model) {
    const glm::dmat4 inv = glm::inverse(model);
    return {glm::dvec3(inv * glm::dvec4(ray.origin, 1.0)), glm::dvec3(inv * glm::dvec4(ray.direction, 0.0))};
}

glm::dvec3 world_normal(const glm::dmat4& model, const glm::dvec3& n_object) {
    return glm::normalize(glm::transpose(glm::inverse(glm::dmat3(model))) * n_object);
}

}  // namespace

std::optional<RayHit> intersect_ellipsoid(const Ray& ray, const glm::dmat4& model) {
    const ObjectRay r = to_object(ray, model);
    // |o + s d|^2 = 1; s is the same parameter as the world ray's t (affine map).
    const double a = glm::dot(r.d, r.d), b = glm::dot(r.o, r.d), c = glm::dot(r.o, r.o) - 1.0;
    const double disc = b * b - a * c;
    if (disc < 0.0) return std::nullopt;
    const double sq = std::sqrt(disc);
    // Numerically stable roots.
    const double q = b >= 0 ? -(b + sq) : -(b - sq);
    double s0 = q / a, s1 = c / q;
    if (s0 > s1) std::swap(s0, s1);
    const double s = s0 > 0.0 ? s0 : s1;
    if (!(s > 0.0)) return std::nullopt;
    const glm::dvec3 p = r.o + s * r.d;
    return RayHit{s, world_normal(model, p), true};
}

std::optional<RayHit> intersect_quad(const Ray& ray, const glm::dmat4& model) {
    const ObjectRay r = to_object(ray, model);
    if (r.d.z == 0.0) return std::nullopt;
    const double s = -r.o.z / r.d.z;
    if (!(s > 0.0)) return std::nullopt;
    const glm::dvec3 p = r.o + s * r.d;
    if (std::abs(p.x) > 1.0 || std::abs(p.y) > 1.0) return std::nullopt;
    glm::dvec3 n = world_normal(model, {0.0, 0.0, 1.0});
    const bool front = glm::dot(n, ray.direction) < 0.0;
    return RayHit{s, front ? n : -n, front};
}

std::optional<RayHit> intersect_box(const Ray& ray, const glm::dmat4& model) {
    const ObjectRay r = to_object(ray, model);
    // Slabs: the entry parameter is the largest of the per-axis entries, the exit the smallest
    // of the exits; the entry axis names the face.
    double enter = -std::numeric_limits<double>::infinity(), leave = std::numeric_limits<double>::infinity();
    int face = -1;
    for (int axis = 0; axis < 3; ++axis) {
        const double o = r.o[axis], d = r.d[axis];
        if (d == 0.0) {
            if (std::abs(o) > 1.0) return std::nullopt;
            continue;
        }
        const double s_neg = (-1.0 - o) / d, s_pos = (1.0 - o) / d;
        const double near = std::min(s_neg, s_pos), far = std::max(s_neg, s_pos);
        if (near > enter) {
            enter = near;
            face = 2 * axis + (s_pos < s_neg ? 1 : 0);  // entering through +axis when moving towards -axis
        }
        leave = std::min(leave, far);
    }
    if (face < 0 || !(enter <= leave) || !(enter > 0.0)) return std::nullopt;
    glm::dvec3 n(0.0);
    n[face / 2] = face % 2 ? 1.0 : -1.0;
    return RayHit{enter, world_normal(model, n), true, face};
}

}  // namespace lambert
