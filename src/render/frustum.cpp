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

bool outside_frustum(const MeshBox& box, const glm::dmat4& clip_from_model) {
    if (!(box.lo.x <= box.hi.x && box.lo.y <= box.hi.y && box.lo.z <= box.hi.z)) return false;
    constexpr double kMargin = 1e-5;
    // Plane k's signed distance d_k(c) > 0 means outside; all six are linear in c.
    constexpr int kPlanes = 6;
    bool all_outside[kPlanes] = {true, true, true, true, true, true};
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec4 p((corner & 1) ? box.hi.x : box.lo.x, (corner & 2) ? box.hi.y : box.lo.y,
                           (corner & 4) ? box.hi.z : box.lo.z, 1.0);
        const glm::dvec4 c = clip_from_model * p;
        const double scale = std::abs(c.x) + std::abs(c.y) + std::abs(c.z) + std::abs(c.w);
        const double d[kPlanes] = {c.x - c.w, -c.x - c.w, c.y - c.w, -c.y - c.w, -c.z, c.z - c.w};
        for (int k = 0; k < kPlanes; ++k)
            if (!(d[k] > kMargin * scale)) all_outside[k] = false;  // NaN: not outside
    }
    for (bool o : all_outside)
        if (o) return true;
    return false;
}

}  // namespace lambert
