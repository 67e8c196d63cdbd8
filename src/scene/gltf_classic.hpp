// glTF's material and light models mapped onto the classic lighting model
// (math/lighting_model.hpp; docs/models.md states the mapping). Both throw InputError whose
// message starts with `context` (the file and the element, e.g. "a.gltf: material 2").
#pragma once

#include <string>

#include <glm/mat4x4.hpp>

#include "math/lighting_model.hpp"
#include "scene/scene.hpp"
#include "scene/tinygltf.hpp"

namespace lambert {

// baseColorFactor as ambient and diffuse (clamped to [0, 1]), emissiveFactor times
// KHR_materials_emissive_strength as emission, no specular; KHR_materials_unlit: emission = the
// base colour, every other term 0.
Material classic_material(const tinygltf::Material& material, const std::string& context);

// A KHR_lights_punctual light placed by the node matrix `world`.
Light classic_light(const tinygltf::Light& light, const glm::dmat4& world, const std::string& context);

// A glTF camera placed by the node matrix `world`: the eye at the node's origin, forward along its
// -Z axis, up along +Y (both normalized), yfov in degrees, znear, and zfar or an infinite far
// plane. Taken as the file has them, never refused here: apply_camera_request checks the one
// that --camera-index selects.
FileCamera file_camera(const tinygltf::Camera& camera, const glm::dmat4& world);

}  // namespace lambert
