// The classic lighting model in double precision: the independent reference that tests and
// benchmarks compare rendered pixels with (docs/lighting.md states the model):
//     c = emission + ambient_mat * scene_ambient
//         + sum_i att_i * spot_i * [ambient_mat * ambient_i + max(n.L_i, 0) * diffuse_mat * diffuse_i
//                                   + f_i * S_i * specular_mat * specular_i]
// With the lecture's inputs (Material::colored, directional lights without specular) this is
// color*ambient + sum of color*diffuse*max(dot(L, N), 0).
#pragma once

#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

#include "math/lighting_model.hpp"

namespace lambert {

// The surface point being lit, all in world space.
struct SurfacePoint {
    glm::dvec3 position{0.0};
    glm::dvec3 normal{0.0};     // unit, already facing the viewer's side on double-sided surfaces; zero: no normal
    glm::dvec3 to_viewer{0.0};  // unit v: normalize(eye - P) (local viewer) or the camera's backward axis
};

glm::dvec3 shade(const Material& material, const Lighting& lighting, const SurfacePoint& point);

// The lecture's form: colour, scene ambient, directional lights (their diffuse only), unit normal.
glm::dvec3 shade(const glm::dvec3& color, const glm::dvec3& ambient, std::span<const Light> lights,
                 const glm::dvec3& unit_normal);

// What a UNORM8 attachment stores for a value: round(255 * clamp(v, 0, 1)).
uint8_t to_unorm8(double v);

}  // namespace lambert
