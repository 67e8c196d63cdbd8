// The classic lighting model's inputs (OpenGL 1.5 §2.14.1, in lambert's world-space form): the
// material of a surface, the lights and the scene-wide switches. Plain data, no behaviour: the
// double-precision reference (math/reference.hpp), the scene readers and the renderer all read
// these same structs. docs/lighting.md states the model.
#pragma once

#include <limits>
#include <vector>

#include <glm/vec3.hpp>

namespace lambert {

struct Material {
    // Not an aggregate on purpose: a braced colour must not silently fill `ambient` alone.
    Material() = default;
    glm::dvec3 ambient{0.8, 0.8, 0.8};   // multiplies the scene's and each light's ambient
    glm::dvec3 diffuse{0.8, 0.8, 0.8};   // the lecture's `color`
    glm::dvec3 specular{0.0, 0.0, 0.0};
    glm::dvec3 emission{0.0, 0.0, 0.0};
    double shininess = 0.0;              // >= 0, no upper limit

    // The lecture's single `color`: ambient = diffuse = c, no specular, no emission.
    static Material colored(const glm::dvec3& c) {
        Material m;
        m.ambient = c;
        m.diffuse = c;
        return m;
    }
    bool operator==(const Material&) const = default;
};

enum class LightType { Directional, Point, Spot };

struct Light {
    Light() = default;  // not an aggregate: see Material
    LightType type = LightType::Directional;
    glm::dvec3 direction{0.0, 0.0, 1.0};  // directional: towards the light, world space (normalized on use)
    glm::dvec3 position{0.0, 0.0, 0.0};   // point and spot: world space
    glm::dvec3 ambient{0.0, 0.0, 0.0};    // RGB intensities
    glm::dvec3 diffuse{1.0, 1.0, 1.0};
    glm::dvec3 specular{1.0, 1.0, 1.0};
    // Point and spot: att = 1 / (k0 + k1 d + k2 d^2), times clamp(1 - (d / range)^4, 0, 1) when
    // range is finite (glTF KHR_lights_punctual's window). k >= 0, not all zero.
    glm::dvec3 attenuation{1.0, 0.0, 0.0};
    double range = std::numeric_limits<double>::infinity();
    // Spot: the axis the cone opens along (world space, normalized on use), GL's cutoff and
    // exponent (cutoff 180 = no cone, spot factor 1), and glTF's smooth edge: when
    // spot_inner_cutoff < spot_cutoff the factor also ramps as
    // clamp((t - cos outer) / (cos inner - cos outer), 0, 1)^2 with outer = spot_cutoff.
    glm::dvec3 spot_direction{0.0, 0.0, -1.0};
    double spot_cutoff = 180.0;        // degrees, [0, 90] or 180
    double spot_exponent = 0.0;        // [0, inf)
    double spot_inner_cutoff = 180.0;  // degrees; >= spot_cutoff: no smooth edge (GL)
    bool operator==(const Light&) const = default;

    static Light directional(const glm::dvec3& towards, const glm::dvec3& diffuse) {
        Light l;
        l.direction = towards;
        l.diffuse = diffuse;
        l.specular = diffuse;
        return l;
    }
};

enum class SpecularModel { BlinnPhong, Phong };
enum class ViewerModel { Local, Infinite };  // v = normalize(eye - P), or the camera's backward axis

struct Lighting {
    glm::dvec3 ambient{0.2, 0.2, 0.2};  // the scene's ambient (the lecture's `ambient`)
    std::vector<Light> lights;
    SpecularModel specular_model = SpecularModel::BlinnPhong;
    ViewerModel viewer = ViewerModel::Local;
};

}  // namespace lambert
