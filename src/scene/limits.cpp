#include "scene/limits.hpp"

#include <stdexcept>

#include "scene/input_error.hpp"

namespace lambert {

void validate(const Scene& scene, const SceneLimits& limits, const std::string& source) {
    if (scene.lighting.lights.size() > kMaxLights)
        throw InputError(source + ": the scene has " + std::to_string(scene.lighting.lights.size()) +
                         " lights; at most " + std::to_string(kMaxLights) + " are supported");
    if (scene.draws.size() > limits.max_draws)
        throw InputError(source + ": the scene has " + std::to_string(scene.draws.size()) + " draws; at most " +
                         std::to_string(limits.max_draws) + " are allowed");
    uint64_t vertices = 0;
    for (const Mesh& m : scene.meshes) vertices += m.positions.size();
    if (vertices > kMaxSceneVertices)  // one draw list's vertex offsets are int32 (render/gpu_mesh.hpp)
        throw InputError(source + ": the scene stores " + std::to_string(vertices) + " vertices; at most " +
                         std::to_string(kMaxSceneVertices) + " are supported");
    uint64_t triangles = 0;
    for (const Draw& d : scene.draws) {
        if (d.mesh >= scene.meshes.size()) throw std::logic_error("validate: a draw names a mesh that does not exist");
        triangles += scene.meshes[d.mesh].indices.size() / 3;  // < 2^32 per mesh, < 2^16 draws: no overflow
    }
    if (triangles > limits.max_triangles)
        throw InputError(source + ": the scene draws " + std::to_string(triangles) + " triangles a frame; at most " +
                         std::to_string(limits.max_triangles) + " are allowed (--max-triangles raises it)");
}

}  // namespace lambert
