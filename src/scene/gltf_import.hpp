// glTF 2.0 importer (.gltf with external or embedded buffers, and .glb), built on tinygltf.
#pragma once

#include <filesystem>
#include <optional>

#include <glm/vec3.hpp>

#include "math/model_stack.hpp"
#include "scene/input_files.hpp"
#include "scene/scene.hpp"

namespace lambert {

// Appends the default scene's meshes, draws and KHR_lights_punctual lights (directional, point,
// spot; at most kMaxLights, refused as they are met) of the
// glTF `file` to `out`, with model = stack.top() * node transforms (see import_model in
// model_import.hpp for the full contract). External buffers are opened through `files`, beneath
// the file's folder; images are never read. The stack is balanced again on return and on throw.
// Throws InputError("<file>: ...") for anything unusable, also when the file would make more than
// max_draws draws; `out` may then hold a partial import, so callers import into a scratch Scene
// and merge only on success.
void import_gltf(InputFiles& files, const InputFile& file, ModelStack& stack, Scene& out,
                 std::optional<Material> material, std::size_t max_draws);

}  // namespace lambert
