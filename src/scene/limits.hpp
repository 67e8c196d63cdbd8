// What one input may ask of lambert, checked before the work it would cause: the budgets of the
// trust model (docs/reliability.md). Every scene source (built-in scenes, scene files, models)
// ends in validate(); the importers check the same numbers while they build, so that a small
// file cannot make them allocate first and refuse later.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/input_files.hpp"
#include "scene/scene.hpp"

namespace lambert {

// The lights one pipeline holds (the shaders' LAMBERT_MAX_LIGHTS; render/ asserts they agree).
inline constexpr std::size_t kMaxLights = 256;
// Texture images: decoded pixels summed over a scene's images (each image within TextureLimits,
// image/texture_decode.hpp, checked on its header), and the largest image file.
inline constexpr uint64_t kMaxScenePixels = uint64_t(1) << 26;  // 256 MiB of RGBA8 before mipmaps
inline constexpr uint64_t kMaxTextureFileBytes = uint64_t(1) << 28;
// Vertices stored by one scene, all meshes together (the renderer addresses them with int32).
inline constexpr uint64_t kMaxSceneVertices = (uint64_t{1} << 31) - 1;

struct SceneLimits {
    static constexpr std::size_t kDefaultMaxDraws = std::size_t{1} << 16;      // 65,536
    static constexpr uint64_t kDefaultMaxTriangles = uint64_t{1} << 26;       // 67,108,864 a frame
    std::size_t max_draws = kDefaultMaxDraws;          // draws of the scene, from every source
    uint64_t max_triangles = kDefaultMaxTriangles;     // triangles drawn per frame, over all draws
    InputLimits files;                                 // bytes read, confinement (input_files.hpp)
};

// Throws InputError("<source>: ...") naming the count and the limit when the scene has more
// lights than kMaxLights, stores more than kMaxSceneVertices vertices, has more draws than
// max_draws, or draws more triangles a frame than
// max_triangles (each draw counts its mesh's triangles; instancing does not make them free).
// Also a draw whose mesh index is out of range is a logic error (std::logic_error): the builders
// never make one.
void validate(const Scene& scene, const SceneLimits& limits, const std::string& source);

}  // namespace lambert
