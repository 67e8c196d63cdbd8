#include "scene/gltf_classic.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "scene/input_error.hpp"

namespace lambert {
namespace {

[[noreturn]] void refuse(const std::string& what) { throw InputError(what); }

}  // namespace

Material classic_material(const tinygltf::Material& mat, const std::string& context) {
    Material m;
    const std::vector<double>& f = mat.pbrMetallicRoughness.baseColorFactor;
    if (f.size() != 4) refuse(context + ": baseColorFactor must have 4 numbers");
    glm::dvec3 base;
    for (int c = 0; c < 3; ++c) {
        if (!std::isfinite(f[static_cast<std::size_t>(c)])) refuse(context + ": baseColorFactor is not finite");
        base[c] = std::clamp(f[static_cast<std::size_t>(c)], 0.0, 1.0);
    }
    m = Material::colored(base);
    // tinygltf fills emissiveFactor with [0, 0, 0] when absent and refuses other lengths.
    const std::vector<double>& e = mat.emissiveFactor;
    if (e.size() != 3) refuse(context + ": emissiveFactor must have 3 numbers");
    double strength = 1.0;
    if (const auto ext = mat.extensions.find("KHR_materials_emissive_strength"); ext != mat.extensions.end()) {
        const tinygltf::Value& v = ext->second;
        if (!v.IsObject()) refuse(context + ": KHR_materials_emissive_strength must be an object");
        if (v.Has("emissiveStrength")) {
            const tinygltf::Value& es = v.Get("emissiveStrength");
            if (!es.IsNumber()) refuse(context + ": KHR_materials_emissive_strength.emissiveStrength must be a number");
            strength = es.GetNumberAsDouble();
            if (!std::isfinite(strength) || strength < 0.0)
                refuse(context + ": KHR_materials_emissive_strength.emissiveStrength must be finite and >= 0");
        }
    }
    for (int c = 0; c < 3; ++c) {
        const double x = e[static_cast<std::size_t>(c)];
        if (!std::isfinite(x)) refuse(context + ": emissiveFactor is not finite");
        m.emission[c] = std::clamp(x, 0.0, 1.0) * strength;
    }
    if (!std::isfinite(m.emission.r + m.emission.g + m.emission.b))
        refuse(context + ": emissiveFactor * emissiveStrength is not finite");
    if (mat.extensions.count("KHR_materials_unlit")) {
        Material unlit;
        unlit.ambient = unlit.diffuse = unlit.specular = glm::dvec3(0.0);
        unlit.emission = base;
        m = unlit;
    }
    return m;
}

// KHR_lights_punctual. The light sits at the node's origin and shines along the node's -Z, so a
// directional light's direction (towards the light) is the node's +Z axis in world space, a spot
// light's spot_direction its -Z axis. Both are normalized; positions take the whole matrix. As the
// extension says, the node's scale moves the light but does not scale its range or cone.
// Point and spot lights fall off with the inverse square of the distance (attenuation [0, 0, 1])
// times the window of `range` when given; a spot's cone is GL's cutoff at outerConeAngle with
// exponent 0 and glTF's smooth edge from innerConeAngle. Colour and intensity: diffuse = specular
// = color * intensity, ambient 0. lambert has no exposure or photometric units: an intensity of
// 1 (1 cd at 1 unit of distance, or 1 lux for a directional light) is an intensity of 1.0.
Light classic_light(const tinygltf::Light& l, const glm::dmat4& world, const std::string& context) {
    Light light;
    if (l.type == "directional") light.type = LightType::Directional;
    else if (l.type == "point") light.type = LightType::Point;
    else if (l.type == "spot") light.type = LightType::Spot;
    else refuse(context + ": unknown type '" + quote_input(l.type) + "' (allowed: directional, point, spot)");

    glm::dvec3 rgb(1.0);
    if (!l.color.empty()) {
        if (l.color.size() != 3) refuse(context + ": color must have 3 numbers");
        rgb = glm::make_vec3(l.color.data());
        if (!std::isfinite(rgb.r + rgb.g + rgb.b) || rgb.r < 0.0 || rgb.g < 0.0 || rgb.b < 0.0)
            refuse(context + ": color must be finite and >= 0");
    }
    if (!std::isfinite(l.intensity) || l.intensity < 0.0) refuse(context + ": intensity must be finite and >= 0");
    light.diffuse = light.specular = rgb * l.intensity;
    light.ambient = glm::dvec3(0.0);
    if (!std::isfinite(light.diffuse.x + light.diffuse.y + light.diffuse.z)) refuse(context + ": color * intensity is not finite");

    const auto axis = [&](double z) {
        const glm::dvec3 dir(world * glm::dvec4(0.0, 0.0, z, 0.0));
        const double len = glm::length(dir);
        if (!(len > 1e-300) || !std::isfinite(len)) refuse(context + ": the node transform gives it no direction");
        return dir / len;
    };
    if (light.type == LightType::Directional) {
        light.direction = axis(1.0);
    } else {
        light.position = glm::dvec3(world[3]);
        light.attenuation = glm::dvec3(0.0, 0.0, 1.0);
        // tinygltf reads a missing range as 0, so 0 means "no range" here; a negative one is refused.
        if (!std::isfinite(l.range) || l.range < 0.0) refuse(context + ": range must be > 0");
        if (l.range > 0.0) light.range = l.range;
    }
    if (light.type == LightType::Spot) {
        const double inner = l.spot.innerConeAngle, outer = l.spot.outerConeAngle;
        if (!std::isfinite(inner) || !std::isfinite(outer) || !(inner >= 0.0 && inner < outer && outer <= std::numbers::pi / 2))
            refuse(context + ": spot cone angles must satisfy 0 <= innerConeAngle < outerConeAngle <= pi/2");
        light.spot_direction = axis(-1.0);
        light.spot_cutoff = std::min(outer * 180.0 / std::numbers::pi, 90.0);  // pi/2 may round above 90
        light.spot_inner_cutoff = inner * 180.0 / std::numbers::pi;
        light.spot_exponent = 0.0;
    }
    return light;
}

FileCamera file_camera(const tinygltf::Camera& camera, const glm::dmat4& world) {
    FileCamera c;
    c.name = camera.name;
    c.orthographic = camera.type == "orthographic";
    c.eye = glm::dvec3(world * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    c.forward = glm::normalize(glm::dmat3(world) * glm::dvec3(0.0, 0.0, -1.0));
    c.up = glm::normalize(glm::dmat3(world) * glm::dvec3(0.0, 1.0, 0.0));
    if (!c.orthographic) {
        c.fov_y_degrees = camera.perspective.yfov * 180.0 / std::numbers::pi;
        c.z_near = camera.perspective.znear;
        if (camera.perspective.zfar > 0.0) c.z_far = camera.perspective.zfar;  // tinygltf's 0: not given
    }
    return c;
}

}  // namespace lambert
