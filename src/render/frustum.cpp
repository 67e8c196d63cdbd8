#include "render/frustum.hpp"

#include <cmath>

namespace lambert {

MeshBox mesh_box(std::span<const glm::vec3> positions) {
    MeshBox b;
    if (positions.empty()) return b;
    b.lo = b.hi = glm::dvec3(positions.front());
    for (const glm::vec3& p : positions) {
        b.lo = glm::min(b.lo, glm::dvec3(p));
        b.hi = glm::max(b.hi, glm::dvec3(p));
    }
    return b;
}

namespace {

constexpr double kMargin = 1e-5;

bool empty(const MeshBox& box) { return !(box.lo.x <= box.hi.x && box.lo.y <= box.hi.y && box.lo.z <= box.hi.z); }

glm::dvec4 clip_corner(const MeshBox& box, const glm::dmat4& clip_from_model, int corner) {
    const glm::dvec4 p((corner & 1) ? box.hi.x : box.lo.x, (corner & 2) ? box.hi.y : box.lo.y,
                       (corner & 4) ? box.hi.z : box.lo.z, 1.0);
    return clip_from_model * p;
}

double magnitude(const glm::dvec4& c) { return std::abs(c.x) + std::abs(c.y) + std::abs(c.z) + std::abs(c.w); }

}  // namespace

bool beyond_near_plane(const MeshBox& box, const glm::dmat4& clip_from_model) {
    if (empty(box)) return false;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec4 c = clip_corner(box, clip_from_model, corner);
        if (!(c.w - c.z > kMargin * magnitude(c))) return false;  // NaN: not beyond
    }
    return true;
}

bool outside_frustum(const MeshBox& box, const glm::dmat4& clip_from_model) {
    if (empty(box)) return false;
    // Plane k's signed distance d_k(c) > 0 means outside; all six are linear in c.
    constexpr int kPlanes = 6;
    bool all_outside[kPlanes] = {true, true, true, true, true, true};
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec4 c = clip_corner(box, clip_from_model, corner);
        const double scale = magnitude(c);
        const double d[kPlanes] = {c.x - c.w, -c.x - c.w, c.y - c.w, -c.y - c.w, -c.z, c.z - c.w};
        for (int k = 0; k < kPlanes; ++k)
            if (!(d[k] > kMargin * scale)) all_outside[k] = false;  // NaN: not outside
    }
    for (bool o : all_outside)
        if (o) return true;
    return false;
}

}  // namespace lambert
