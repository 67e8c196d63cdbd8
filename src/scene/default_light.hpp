// The light lambert adds to a scene that brings none of its own (a model without
// KHR_lights_punctual lights, a scene file without a "lights" key): white, diffuse and specular
// 0.85, from the upper left in front of the camera. It keeps that place relative to the camera:
// the camera options turn it with the view (scene/camera_request.hpp), so `--view back` lights
// the back as the default view lights the front. A turntable (--frames) turns the camera only.
#pragma once

#include <string>

#include <glm/vec3.hpp>

#include "math/camera.hpp"
#include "math/lighting_model.hpp"

namespace lambert {

// Where the light comes from (towards the light, world space) for a model's default view, the
// camera looking from (0.3, 0.35, 1) with +Y up (scene/scene_source.cpp).
inline constexpr glm::dvec3 kDefaultLightDirection{-0.4, 0.7, 0.6};
inline constexpr glm::dvec3 kModelViewDirection{0.3, 0.35, 1.0};
inline constexpr double kDefaultLightIntensity = 0.85;

// The default light placed for `camera` as it is for the model's default view.
Light default_light_for(const Camera& camera);

// A directional light as a scene-file light object (docs/scene-format.md#lights) on one line,
// every number in the shortest form that reads back to the same double.
std::string light_json(const Light& light);

// `light` turned by the rotation that takes camera `from`'s axes (right, up, back) to `to`'s:
// the same direction relative to the camera. Position and spot axis turn about the targets.
Light turned_with_camera(const Light& light, const Camera& from, const Camera& to);

}  // namespace lambert
