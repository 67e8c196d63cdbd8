// Model importers: glTF 2.0 (.gltf, .glb) and Wavefront OBJ (.obj), appending to a Scene.
//
// Policies (see the implementation files for details):
//  - Only triangles are drawn. A glTF primitive in POINTS/LINES/LINE_LOOP/LINE_STRIP mode makes
//    the whole file an InputError (lambert draws triangles only); OBJ `l` and `p` elements are
//    skipped, and a file with no faces at all is an InputError ("no faces").
//  - A file that yields nothing to draw is an InputError.
//  - glTF cameras are kept in Scene::cameras, placed by their nodes (the first kMaxFileCameras).
//  - glTF base colour textures and their TEXCOORD_n (scene/gltf_textures.hpp: what is refused,
//    what is drawn untextured with a warning in Scene::warnings) and COLOR_0 are read; other
//    textures, skins (bind pose is drawn), morph targets are ignored without error. A glTF extensionsRequired entry that would change the geometry
//    (Draco, meshopt, ...) is an InputError.
//  - Material: glTF baseColorFactor (rgb, clamped to [0, 1]) as ambient and diffuse,
//    emissiveFactor (x KHR_materials_emissive_strength) as emission, KHR_materials_unlit as
//    emission only; OBJ Ka, Kd, Ks, Ns, Ke. A primitive or face without a material gets the
//    default Draw{}.material. doubleSided only comes from glTF.
//  - Lights: glTF KHR_lights_punctual directional, point and spot lights (docs/models.md).
//  - OBJ: a missing or unreadable .mtl is not an error; the affected faces get the default
//    colour. There is no warning channel, so this is silent.
//  - glTF node graphs must be trees: cycles, nodes with two parents and hierarchies deeper than
//    1000 levels are InputErrors.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "math/model_stack.hpp"
#include "scene/input_files.hpp"
#include "scene/scene.hpp"

namespace lambert {

// How OBJ faces without normals get them (docs/models.md#obj-normals): by the file's `s` groups
// (smooth within a group, flat with `s off` or `s 0`, and flat when the file has no `s` at all,
// as Blender and f3d draw them), flat everywhere, or smoothed across edges where the faces'
// normals differ by at most obj_smooth_angle degrees, whatever the groups say.
struct ImportOptions {
    bool obj_flat_normals = false;        // every face without normals flat
    std::optional<double> obj_smooth_angle;  // degrees, 0 .. 180 (not with obj_flat_normals)
    std::size_t max_draws = std::size_t{1} << 16;  // refused while importing, before the work
};

// Loads the model `file`, opened through `files` (which opens what it names under the trust
// model of input_files.hpp): .gltf/.glb (tinygltf) or .obj (tinyobjloader), chosen by the
// extension of `path`, the name the file was opened as (case-insensitive). Appends the file's meshes to scene.meshes and one Draw per mesh primitive
// instance to scene.draws, with model = stack.top() * (the file's node transforms), walking the
// file's node hierarchy with the given ModelStack push/pop (the stack is left as it was).
// `material` (if set) replaces the file's materials. glTF KHR_lights_punctual lights are
// appended to scene.lighting.lights in world space: a directional light's direction is the unit
// vector towards the light (the node's +Z axis), a point or spot light sits at the node's origin,
// a spot's axis is the node's -Z axis; diffuse = specular = color * intensity. More than
// kMaxLights lights in one file is an InputError, raised before they are built.
// Throws InputError naming the file and the reason (and field/line where known) for anything
// unusable; on a throw, `scene` and `stack` are unchanged (strong guarantee).
// More draws than options.max_draws is an InputError, raised before they are built.
void import_model(InputFiles& files, const InputFile& file, const std::filesystem::path& path, ModelStack& stack,
                  Scene& scene, std::optional<Material> material, const ImportOptions& options);

// The same for a model at `path`, opened with the default InputLimits (tests, fuzzing).
void import_model(const std::filesystem::path& path, ModelStack& stack, Scene& scene,
                  std::optional<Material> material, const ImportOptions& options);

// The extension of `path`, lower-cased (".gltf", ".obj", ...): how formats are told apart.
std::string model_extension(const std::filesystem::path& path);
// The largest file the format of `path` may have (kMaxObjBytes for .obj, else kMaxGltfBytes).
std::uint64_t max_model_bytes(const std::filesystem::path& path);

// The largest model file of each format (the whole input has InputLimits::max_bytes besides).
inline constexpr std::uint64_t kMaxGltfBytes = std::uint64_t{1} << 31;  // tinygltf takes 32-bit sizes
inline constexpr std::uint64_t kMaxObjBytes = std::uint64_t{1} << 30;
inline constexpr std::uint64_t kMaxMtlBytes = std::uint64_t{1} << 24;   // 16 MiB of materials

// A parser's message as one line: trailing newlines dropped, inner ones turned into "; ", at
// most 2 * kMaxQuotedBytes of it kept (see quote_input()); `fallback` when nothing is left.
std::string one_line(std::string message, const char* fallback);

}  // namespace lambert
