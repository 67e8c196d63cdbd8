// What the command line asks of the camera (`render`, `render --frames` and `view` alike:
// --camera-index, --view, --camera-position, --camera-target, --camera-up, --fov, --azimuth,
// --elevation), applied to a loaded scene by load_scene (scene/scene_source.hpp), so that the
// viewer's reload keeps it. docs/cli.md#camera states the rules; in order:
//
//  1. The base: the model file's camera number --camera-index (Scene::cameras), else the scene's
//     own camera (a scene file's, the built-in scene's, or the fitted camera of a model).
//  2. --view NAME: a camera fitted to the scene's bounds from that side (front is +Z, glTF's
//     front, towards the viewer), with the view's up.
//  3. --fov, --camera-up, --camera-position, --camera-target replace those fields.
//  4. --azimuth turns the view direction about the up vector through the target (right-handed:
//     from the front, +90 is the right view), then --elevation about the camera's right axis
//     (positive looks from higher up); the up vector stays as it is.
//  5. A fitted camera (step 1 or 2 fitted, and neither position nor target given) is fitted
//     again from its final direction, field of view and up, so the whole scene stays in the
//     image; any other camera keeps its distance to the target. The near plane comes from the
//     fit, or, when the eye or the target moved, from the bounds as for a scene-file camera
//     without "near" (no far plane); when only the lens or up changed, the planes are kept.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "scene/scene.hpp"

namespace lambert {

enum class NamedView { Front, Back, Left, Right, Top, Bottom, Iso };

// "front", "back", "left", "right", "top", "bottom", "iso"; nullopt for anything else.
std::optional<NamedView> parse_named_view(std::string_view name);
inline constexpr const char* kNamedViews = "front, back, left, right, top, bottom, iso";

// The direction from the target towards the eye (unit) and the up vector of a named view: front
// +Z, back -Z, right +X, left -X (up +Y); top +Y with up -Z, bottom -Y with up +Z; iso
// (1, 1, 1)/sqrt(3) with up +Y (front, right and top faces seen equally).
struct ViewAxes {
    glm::dvec3 direction;
    glm::dvec3 up;
};
ViewAxes view_axes(NamedView view);

struct CameraRequest {
    std::optional<uint32_t> file_camera;  // --camera-index
    std::optional<NamedView> view;
    std::optional<glm::dvec3> position, target, up;
    std::optional<double> fov_y_degrees;  // 1 .. 170, as in scene files
    double azimuth_degrees = 0.0, elevation_degrees = 0.0;

    bool empty() const {
        return !file_camera && !view && !position && !target && !up && !fov_y_degrees && azimuth_degrees == 0.0 &&
               elevation_degrees == 0.0;
    }
};

// A request that cannot be met for this scene, or that contradicts itself; what() names the
// option(s) and the reason. A usage error for the command line (exit 2).
class CameraRequestError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// Replaces scene.camera as the rules above say (scene.fit_direction is updated to match); an
// empty request changes nothing. `aspect` is the image's, for fitting. Throws CameraRequestError.
void apply_camera_request(Scene& scene, const CameraRequest& request, double aspect);

// The camera as a scene-file "camera" object (docs/scene-format.md#camera) on one line, e.g.
// {"eye": [1, 2, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 40, "near": 0.5}: every
// number in the shortest form that reads back to the same double, so a scene file with this
// object renders the same pixels. "far" only when the far plane is finite.
std::string camera_json(const Camera& camera);

}  // namespace lambert
