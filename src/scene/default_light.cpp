#include "scene/default_light.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <nlohmann/json.hpp>

namespace lambert {
namespace {

// Columns: the camera's right, up and backward axes in world space (orthonormal).
glm::dmat3 axes(const Camera& c) {
    const glm::dvec3 back = glm::normalize(c.eye - c.target);
    const glm::dvec3 right = glm::normalize(glm::cross(c.up, back));
    return glm::dmat3(right, glm::cross(back, right), back);
}

std::string number(double v) { return nlohmann::json(v).dump(); }

std::string triple(const glm::dvec3& v) { return "[" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + "]"; }

}  // namespace

std::string light_json(const Light& l) {
    return "{\"direction\": " + triple(l.direction) + ", \"diffuse\": " + triple(l.diffuse) + ", \"specular\": " +
           triple(l.specular) + "}";
}

Light turned_with_camera(const Light& light, const Camera& from, const Camera& to) {
    const glm::dmat3 r = axes(to) * glm::transpose(axes(from));
    Light l = light;
    l.direction = r * light.direction;
    l.spot_direction = r * light.spot_direction;
    l.position = to.target + r * (light.position - from.target);
    return l;
}

Light default_light_for(const Camera& camera) {
    Camera model_view;
    model_view.eye = kModelViewDirection;
    model_view.target = glm::dvec3(0.0);
    model_view.up = {0.0, 1.0, 0.0};
    return turned_with_camera(Light::directional(kDefaultLightDirection, glm::dvec3(kDefaultLightIntensity)), model_view, camera);
}

}  // namespace lambert
