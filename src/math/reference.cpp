#include "math/reference.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace lambert {

glm::dvec3 shade(const glm::dvec3& color, const glm::dvec3& ambient,
                 std::span<const DirectionalLight> lights, const glm::dvec3& unit_normal) {
    glm::dvec3 sum = color * ambient;
    for (const DirectionalLight& l : lights) {
        const double n_dot_l = glm::dot(glm::normalize(l.direction), unit_normal);
        sum += color * l.diffuse * std::max(n_dot_l, 0.0);
    }
    return sum;
}

uint8_t to_unorm8(double v) {
    if (!(v > 0.0)) return 0;  // also NaN -> 0
    if (v >= 1.0) return 255;
    return static_cast<uint8_t>(std::lround(v * 255.0));
}

}  // namespace lambert
