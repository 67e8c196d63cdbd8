// Scene files: JSON documents that drive the lecture's ModelStack (format in
// docs/scene-format.md, examples in assets/scenes/). Every node pushes the stack, applies its
// transform list in order (each entry post-multiplies, so the last entry acts first on the
// vertices), draws its mesh, visits its children, and pops.
#pragma once

#include <filesystem>

#include "scene/camera_request.hpp"
#include "scene/limits.hpp"
#include "scene/model_import.hpp"
#include "scene/scene.hpp"

namespace lambert {

struct SceneFileOptions {
    ImportOptions import;
    double aspect = 16.0 / 9.0;  // of the image, for "fit" cameras
    SceneLimits limits;          // draws (checked while building), files (confinement, bytes read)
    CameraRequest camera;        // the command line's camera options: applied by load_scene, not here
};

// Throws InputError naming the file, the JSON path (or line and column for syntax errors) and
// the reason for anything unusable, including a scene that draws nothing. Mesh files resolve
// beneath the scene file's folder (input_files.hpp). The whole scene is not validate()d here:
// load_scene (scene_source.hpp) does that for every source.
Scene load_scene_file(const std::filesystem::path& path, const SceneFileOptions& options);

}  // namespace lambert
