// glTF 2.0 importer (.gltf with external or embedded buffers, and .glb), built on tinygltf.
#pragma once

#include <filesystem>
#include <optional>

#include <glm/vec3.hpp>

#include "math/model_stack.hpp"
#include "scene/scene.hpp"

namespace lambert {

// Appends the default scene's meshes, draws and KHR_lights_punctual directional lights of the
// glTF file at `path` to `out`, with model = stack.top() * node transforms (see import_model in
// model_import.hpp for the full contract). The stack is balanced again on return and on throw.
// Throws InputError("<path>: ...") for anything unusable; `out` may then hold a partial import,
// so callers import into a scratch Scene and merge only on success.
void import_gltf(const std::filesystem::path& path, ModelStack& stack, Scene& out,
                 std::optional<glm::dvec3> color);

}  // namespace lambert
