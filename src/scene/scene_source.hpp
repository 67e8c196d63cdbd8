// Where a scene comes from: the one entry point the subcommands use.
#pragma once

#include <string>

#include "scene/scene_file.hpp"

namespace lambert {

// `spec` is a built-in scene name ("default", or "clear": background only), a scene file
// (.json), or a model file (.gltf, .glb, .obj) shown alone with a fitted camera, ambient 0.15
// and one white light from the upper front-left (or the file's own directional lights).
// Every source ends in validate(scene, options.limits) (limits.hpp). Throws InputError for
// anything else or anything unusable, naming the file and the reason.
Scene load_scene(const std::string& spec, const SceneFileOptions& options);

}  // namespace lambert
