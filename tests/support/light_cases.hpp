// Small builders of lighting-model inputs shared by the GPU and CPU tests of the model.
#pragma once

#include <glm/vec3.hpp>

#include "math/lighting_model.hpp"

namespace lambert::test {

// A warm diffuse colour (ambient = diffuse) with a grey highlight of the given shininess.
inline Material shiny(double shininess) {
    Material m = Material::colored({0.5, 0.35, 0.25});
    m.specular = {0.6, 0.6, 0.6};
    m.shininess = shininess;
    return m;
}

// A point light at `p` with attenuation `k`, slightly warm diffuse and white specular.
inline Light point_at(const glm::dvec3& p, const glm::dvec3& k = {1.0, 0.0, 0.0}) {
    Light l;
    l.type = LightType::Point;
    l.position = p;
    l.attenuation = k;
    l.diffuse = {0.9, 0.85, 0.8};
    l.specular = {1.0, 1.0, 1.0};
    return l;
}

inline Lighting lit_by(const Light& l, const glm::dvec3& ambient) {
    Lighting lighting;
    lighting.ambient = ambient;
    lighting.lights.push_back(l);
    return lighting;
}

}  // namespace lambert::test
