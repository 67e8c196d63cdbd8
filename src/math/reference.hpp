// The lecture's lighting model in double precision: the independent reference that tests and
// benchmarks compare rendered pixels with.
//     value = color*ambient + sum over lights of color*diffuse*max(dot(L, N), 0)
// L: unit vector towards the light, N: unit surface normal, both in world space.
#pragma once

#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

namespace lambert {

struct DirectionalLight {
    glm::dvec3 direction{0.0, 0.0, 1.0};  // towards the light, world space (normalized on use)
    glm::dvec3 diffuse{1.0, 1.0, 1.0};     // RGB intensity
};

glm::dvec3 shade(const glm::dvec3& color, const glm::dvec3& ambient,
                 std::span<const DirectionalLight> lights, const glm::dvec3& unit_normal);

// What a UNORM8 attachment stores for a value: round(255 * clamp(v, 0, 1)).
uint8_t to_unorm8(double v);

}  // namespace lambert
