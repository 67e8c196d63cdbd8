// The terms and light kinds of the classic model a scene uses, chosen from the scene next to the
// pipeline variant (render/variant.hpp), and everything derived from that choice: the shader
// modules (by their defines in the CMakeLists.txt table), the specialization constants, the
// push-constant range, and the packed light and material records the shaders read
// (shaders/interface.glsl describes the records). A term that is off costs nothing: no vertex
// stream, varying or push-constant byte, no buffer field and no instruction.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "math/camera.hpp"
#include "math/lighting_model.hpp"
#include "render/variant.hpp"
#include "scene/draw_list.hpp"

namespace lambert {

struct ShaderFeatures {
    Variant variant = Variant::Full;
    bool normal_output = false;    // NORMAL_OUT: the fragment stage writes its shading normal (normal channels)
    bool world_position = false;   // WORLD_POS: the fragment stage gets the position
    bool material_buffer = false;  // MATERIALS: materials come from the Materials buffer
    bool vertex_color = false;     // VERTEX_COLOR: a colour stream tints ambient and diffuse
    bool texture = false;          // TEXTURE: a base colour texture (UV stream, set 1) tints them too
    // With texture: the other maps, each a set of its own after set 1 (texture_sets), each a module
    // define: EMISSION_MAP multiplies the emission colour, SPECULAR_MAP the specular colour,
    // AMBIENT_MAP the ambient colour where that does not follow the base texture.
    bool emission_map = false, specular_map = false, ambient_map = false;
    uint32_t directional = 0, point = 0, spot = 0;
    bool ambient = false, light_ambient = false, diffuse = false, specular = false, emission = false;
    bool attenuation = false, range = false, smooth_cone = false, phong = false, local_viewer = false;
    // Materials buffer records, in vec4 units: ambient shares diffuse's slot when every material
    // has both equal, or when only one of the two is read.
    bool shared_ambient = true;
    uint32_t mat_stride = 1, mat_ambient = 0, mat_diffuse = 0, mat_specular = 0, mat_emission = 0;
    bool operator==(const ShaderFeatures&) const = default;
};

struct FeatureChoice {
    ShaderFeatures features;
    VariantChoice variant;
    std::vector<std::string> explain;  // one line per term or input: kept or left out, and why
};

// What the draws' materials have at all (computed once per scene; choose_features then costs
// O(lights), which matters where it runs every frame: the viewer's Renderer::set_lighting).
struct MaterialSummary {
    bool ambient = false, diffuse = false, specular = false, emission = false;
    bool shared_ambient = true;  // every material has ambient == diffuse
    // A textured draw keeps its ambient colour untextured (Draw::texture_tints_ambient false), or
    // a draw has an ambient texture of its own: the ambient colour then comes from the Materials
    // buffer, whose ambient slot says per record whether the base texture multiplies it.
    bool untextured_ambient = false;
};
MaterialSummary summarize_materials(const DrawList& draws);

// `lighting` is the scene's or a replacement (Renderer::set_lighting): the light-side choices
// come from it, the material-side ones from the draws.
// `force` replaces the variant (normal source, shading) the scene would get; a forced variant
// without normals leaves out the diffuse and specular terms.
// `normal_output`: the target has normal channels (TargetFormat::normal), so the fragment stage
// writes the shading normal; a scene that needs no normal for its lighting then gets the rigid or
// full variant instead of ambient (same colours: the terms stay those of the lighting). A forced
// variant without normals is a std::invalid_argument.
FeatureChoice choose_features(const DrawList& draws, const MaterialSummary& materials, const Lighting& lighting,
                              std::optional<Variant> force, bool normal_output = false);
FeatureChoice choose_features(const DrawList& draws, const Lighting& lighting, std::optional<Variant> force,
                              bool normal_output = false);

// For a new lighting of an uploaded scene (Renderer::set_lighting): keeps `uploaded`'s materials
// buffer and its layout, and leaves off every term whose material field it lacks. Terms can be
// switched off this way, not on beyond what the scene was uploaded with.
void keep_material_layout(ShaderFeatures& f, const ShaderFeatures& uploaded);

// Every term, input and buffer field switched on, whatever the scene uses (light counts and the
// variant stay): the widest pipeline that can draw the scene. It must draw the same pixels as
// the choice it widens; tests and benches use it to show that leaving terms out changes nothing.
void widen_to_all_terms(ShaderFeatures& f);

// The specialization constants, indexed by the LAMBERT_SC_* ids. `clamp_vertex_color` is the
// target's (LAMBERT_SC_CLAMP_VERTEX_COLOR): true for 8-bit targets, false for float ones.
std::vector<uint32_t> specialization_constants(const ShaderFeatures& f, bool clamp_vertex_color);

// Bytes of push constants the pipeline's layout declares (and each draw pushes).
uint32_t push_constant_bytes(const ShaderFeatures& f);

// Names of the embedded shader modules for `f`, found in the CMakeLists.txt table by defines.
struct ModulePair {
    const char* vertex;
    const char* fragment;
};
ModulePair shader_modules(const ShaderFeatures& f);

// Every pipeline shape lambert can build: each variant with and without the position varying,
// the materials buffer, the vertex colours and the texture, with the materials buffer and the
// texture also with each combination of the other maps (the specular map where there are
// normals), and each of those with normals also with the normal output. check-shaders and the tests go through this list.
struct PipelineShape {
    ShaderFeatures features;  // variant, world_position, material_buffer, vertex_color set; terms as for a lit scene
    ModulePair modules;
    uint32_t push_constant_bytes;
    std::string label;        // e.g. "full+position+materials"
};
std::vector<PipelineShape> all_pipeline_shapes();

// The texture sets a pipeline for `f` binds, in set order from LAMBERT_TEXTURE_SET on: the base
// colour texture's (with f.texture), then those of the emission, specular and ambient maps it
// reads (shaders/lighting.glsl numbers them the same way). Empty without a texture.
enum class TextureMap { Base, Emission, Specular, Ambient };
std::vector<TextureMap> texture_sets(const ShaderFeatures& f);
// The draw's texture for `map` (an index into Scene::textures, or -1).
int32_t map_texture(const Draw& d, TextureMap map);

// Light records for the Lights buffer, in the order the shaders read them (directional, point,
// spot), positions camera-relative to `camera` (subtracted in double).
std::vector<glm::vec4> pack_lights(const Lighting& lighting, const ShaderFeatures& f, const Camera& camera);
// Upper bound of pack_lights' size for any lighting of at most `lights` lights.
std::size_t max_light_vec4s(std::size_t lights);

// The distinct materials of `draws` (in first-use order) and each draw's index into them. A
// material counts as another when a textured draw leaves its ambient colour untextured (or to
// its own ambient texture).
struct MaterialTable {
    std::vector<Material> materials;
    std::vector<char> ambient_textured;   // per material: the texture multiplies its ambient colour
    std::vector<uint32_t> draw_material;  // per draw of the DrawList
};
MaterialTable material_table(const DrawList& draws);
// Material records for the Materials buffer (only the fields a live term reads). With a texture,
// w of the slot the ambient colour is read from is 1 where the texture multiplies it, else 0.
std::vector<glm::vec4> pack_materials(const MaterialTable& table, const ShaderFeatures& f);

}  // namespace lambert
