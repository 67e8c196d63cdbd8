#include "render/shader_features.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string_view>

#include <glm/geometric.hpp>

#include <lambert/shader_sources.hpp>
#include "render/gpu_interface.hpp"

namespace lambert {
namespace {

bool any(const glm::dvec3& c) { return c.r > 0.0 || c.g > 0.0 || c.b > 0.0; }

std::string on_off(bool on, const std::string& what, const std::string& why) {
    return std::string(on ? "  + " : "  - ") + what + ": " + why;
}

// Offsets of the fields of a light record, in vec4 units (shaders/interface.glsl).
struct LightLayout {
    uint32_t ambient = 0, diffuse = 0, specular = 0, attenuation = 0, spot = 0;
    uint32_t dir_stride = 1, point_stride = 1, spot_stride = 3;
};

LightLayout light_layout(const ShaderFeatures& f) {
    LightLayout l;
    uint32_t next = 1;  // [0]: direction or position
    if (f.light_ambient) l.ambient = next++;
    if (f.diffuse) l.diffuse = next++;
    if (f.specular) l.specular = next++;
    l.dir_stride = next;
    if (f.attenuation || f.range) l.attenuation = next++;
    l.point_stride = next;
    l.spot = next;
    l.spot_stride = next + 2;
    return l;
}

void set_material_layout(ShaderFeatures& f) {
    uint32_t next = 0;
    const bool ambient = f.ambient || f.light_ambient;
    if (!ambient || !f.diffuse) f.shared_ambient = true;  // only one of the two is read: one slot
    f.mat_diffuse = f.mat_ambient = f.mat_specular = f.mat_emission = 0;
    if (f.diffuse || ambient) f.mat_diffuse = next++;
    f.mat_ambient = f.mat_diffuse;
    if (ambient && !f.shared_ambient) f.mat_ambient = next++;
    if (f.specular) f.mat_specular = next++;
    if (f.emission) f.mat_emission = next++;
    f.mat_stride = std::max<uint32_t>(next, 1);
}

// The module with exactly these defines (absent defines count as 0) in the CMakeLists.txt table.
const char* find_module(std::string_view stage, const std::map<std::string, int>& want) {
    for (const ShaderVariantSource& s : shader_variant_sources()) {
        if (s.stage != stage) continue;
        std::map<std::string, int> have;
        std::string_view d = s.defines;
        while (!d.empty()) {
            const std::size_t comma = d.find(',');
            const std::string_view item = d.substr(0, comma);
            const std::size_t eq = item.find('=');
            have[std::string(item.substr(0, eq))] = eq == std::string_view::npos ? 1 : std::stoi(std::string(item.substr(eq + 1)));
            d = comma == std::string_view::npos ? std::string_view() : d.substr(comma + 1);
        }
        bool match = true;
        for (const auto& [k, v] : want) {
            const auto it = have.find(k);
            match = match && (it == have.end() ? 0 : it->second) == v;
        }
        for (const auto& [k, v] : have) match = match && (want.count(k) || v == 0);
        if (match) return s.name.data();  // generated from string literals: NUL-terminated
    }
    std::string what;
    for (const auto& [k, v] : want) what += " " + k + "=" + std::to_string(v);
    throw std::logic_error("no " + std::string(stage) + " shader module with" + what + " in the CMakeLists.txt table");
}

glm::vec4 v4(const glm::dvec3& v, double w = 0.0) { return glm::vec4(glm::vec3(v), static_cast<float>(w)); }

double cos_degrees(double deg) { return std::cos(deg * std::numbers::pi / 180.0); }

// Unit vector along v, or zero when v has no usable direction (zero, NaN or infinite length), as
// the reference does (math/reference.cpp): the shader then sees n.L = 0 or a spot t = 0, never the
// NaN that glm::normalize would give (a NaN in max(n.L, 0) is undefined in GLSL).
glm::dvec3 unit_or_zero(const glm::dvec3& v) {
    const double len = glm::length(v);
    return (len > 0.0 && std::isfinite(len)) ? v / len : glm::dvec3(0.0);
}

}  // namespace

MaterialSummary summarize_materials(const DrawList& list) {
    MaterialSummary m;
    for (const PreparedDraw& d : list.draws) {
        const Material& mat = d.draw.material;
        m.ambient = m.ambient || any(mat.ambient);
        m.diffuse = m.diffuse || any(mat.diffuse);
        m.specular = m.specular || any(mat.specular);
        m.emission = m.emission || any(mat.emission);
        m.shared_ambient = m.shared_ambient && mat.ambient == mat.diffuse;
        m.untextured_ambient = m.untextured_ambient || (d.draw.base_texture >= 0 && !d.draw.texture_tints_ambient) ||
                               d.draw.ambient_texture >= 0;
    }
    return m;
}

FeatureChoice choose_features(const DrawList& list, const Lighting& lighting, std::optional<Variant> force,
                              bool normal_output) {
    return choose_features(list, summarize_materials(list), lighting, force, normal_output);
}

FeatureChoice choose_features(const DrawList& list, const MaterialSummary& materials, const Lighting& lighting,
                              std::optional<Variant> force, bool normal_output) {
    FeatureChoice out;
    ShaderFeatures& f = out.features;
    out.variant = choose_variant(list);
    if (normal_output && !info(out.variant.variant).normals)  // the normal channels need a normal
        out.variant = list.features.general_transform
                          ? VariantChoice{Variant::Full, "the normal channels need normals (no lighting term does), and a "
                                                         "transform has non-uniform scale, shear or is singular"}
                          : VariantChoice{Variant::Rigid, "the normal channels need normals (no lighting term does); every "
                                                          "transform is rigid or uniformly scaled"};
    if (force && *force != out.variant.variant)
        out.variant = {*force, std::string("forced by the caller (would be ") + info(out.variant.variant).name + ")"};
    f.variant = out.variant.variant;
    const VariantInfo& vi = info(f.variant);
    if (normal_output && !vi.normals)
        throw std::invalid_argument(std::string("the normal channels need a variant with normals; ") + vi.name +
                                    " has none");
    f.normal_output = normal_output;
    out.explain.push_back(on_off(f.normal_output, "normal output",
                                 f.normal_output ? "the target has normal channels: a second colour attachment"
                                                 : "no normal channels asked for"));

    const bool mat_ambient = materials.ambient, mat_emission = materials.emission;
    f.shared_ambient = materials.shared_ambient;
    bool light_ambient = false, light_diffuse = false, light_specular = false;
    for (const Light& l : lighting.lights) {
        light_ambient = light_ambient || any(l.ambient);
        light_diffuse = light_diffuse || any(l.diffuse);
        light_specular = light_specular || any(l.specular);
        switch (l.type) {
            case LightType::Directional: ++f.directional; break;
            case LightType::Point: ++f.point; break;
            case LightType::Spot: ++f.spot; break;
        }
        if (l.type != LightType::Directional) {
            f.attenuation = f.attenuation || l.attenuation != glm::dvec3(1.0, 0.0, 0.0);
            f.range = f.range || std::isfinite(l.range);
        }
        if (l.type == LightType::Spot) f.smooth_cone = f.smooth_cone || l.spot_inner_cutoff < l.spot_cutoff;
    }
    auto& e = out.explain;
    e.push_back("  lights: " + std::to_string(f.directional) + " directional, " + std::to_string(f.point) + " point, " +
                std::to_string(f.spot) + " spot");
    f.emission = mat_emission;
    e.push_back(on_off(f.emission, "emission", f.emission ? "a material emits" : "no material emits"));
    f.ambient = any(lighting.ambient) && mat_ambient;
    e.push_back(on_off(f.ambient, "scene ambient", f.ambient ? "non-zero, and a material reflects it"
                                                             : "zero, or no material reflects ambient light"));
    f.light_ambient = light_ambient && mat_ambient;
    e.push_back(on_off(f.light_ambient, "light ambient", f.light_ambient ? "a light has ambient intensity"
                                                                         : "no light has ambient intensity a material reflects"));
    f.diffuse = light_diffuse && materials.diffuse && vi.normals;
    e.push_back(on_off(f.diffuse, "diffuse", f.diffuse             ? "a light and a material both have it"
                                             : !vi.normals         ? "the forced variant has no normals"
                                                                   : "no light with diffuse reaches a diffuse material"));
    f.specular = light_specular && materials.specular && vi.normals;
    e.push_back(on_off(f.specular, "specular", f.specular           ? "a light and a material both have it"
                                               : !vi.normals        ? "the forced variant has no normals"
                                                                    : "no light with specular reaches a specular material"));
    const bool positioned = f.point + f.spot > 0;
    f.attenuation = f.attenuation && positioned;
    e.push_back(on_off(f.attenuation, "attenuation", f.attenuation ? "a point or spot light has k other than [1, 0, 0]"
                                                                   : "every positioned light has k = [1, 0, 0], or there is none"));
    e.push_back(on_off(f.range, "range window", f.range ? "a light has a finite range" : "no light has a range"));
    e.push_back(on_off(f.smooth_cone, "smooth cone edge", f.smooth_cone ? "a spot light has an inner cone" : "no spot light has one"));
    f.phong = f.specular && lighting.specular_model == SpecularModel::Phong;
    f.local_viewer = f.specular && lighting.viewer == ViewerModel::Local;
    if (f.specular) {
        e.push_back(std::string("  specular model: ") + (f.phong ? "Phong, max(r.v, 0)^shininess" : "Blinn-Phong, max(n.h, 0)^shininess"));
        e.push_back(std::string("  viewer: ") + (f.local_viewer ? "local, v = normalize(eye - P)" : "infinite, v = the camera's backward axis"));
    }
    f.world_position = !vi.per_vertex && (positioned || f.local_viewer);
    e.push_back(on_off(f.world_position, "position varying",
                       vi.per_vertex ? "shaded per vertex" : f.world_position ? "positioned lights or a local viewer"
                                                                              : "no term needs the position"));
    const bool ambient = f.ambient || f.light_ambient;
    f.emission_map = list.features.emission_maps && f.emission;
    f.specular_map = list.features.specular_maps && f.specular;
    f.ambient_map = list.features.ambient_maps && ambient;
    const bool maps = f.emission_map || f.specular_map || f.ambient_map;
    f.texture = (list.features.textures && (ambient || f.diffuse)) || maps;
    const bool own_ambient = ambient && f.texture && materials.untextured_ambient;
    f.material_buffer = f.specular || f.emission || (ambient && f.diffuse && !f.shared_ambient) || own_ambient;
    set_material_layout(f);
    e.push_back(on_off(f.material_buffer, "materials buffer",
                       own_ambient       ? "a textured draw keeps its ambient colour untextured (an OBJ Ka without map_Ka)"
                       : f.material_buffer ? "a live term needs more than one colour per draw"
                                           : "one pushed colour per draw is enough"));
    f.vertex_color = list.features.vertex_colors && (ambient || f.diffuse);
    e.push_back(on_off(f.vertex_color, "vertex colours",
                       f.vertex_color                ? "a mesh has them (COLOR_0): they tint ambient and diffuse"
                       : list.features.vertex_colors ? "no ambient or diffuse term reads them"
                                                     : "no mesh has them"));
    const bool base_read = list.features.textures && (ambient || f.diffuse);
    e.push_back(on_off(f.texture, "base colour texture",
                       base_read && materials.untextured_ambient
                           ? "a draw has one (glTF baseColorTexture, OBJ map_Kd) and texture coordinates: it tints "
                             "diffuse, and ambient where that follows diffuse"
                       : base_read              ? "a draw has one (glTF baseColorTexture, OBJ map_Kd) and texture coordinates: "
                                                  "it tints diffuse and ambient"
                       : maps && !list.features.textures ? "no draw has one; texture coordinates for the other maps (white)"
                       : maps                   ? "no ambient or diffuse term reads it; texture coordinates for the other maps (white)"
                       : list.features.textures ? "no ambient or diffuse term reads it"
                                                : "no draw has a texture with texture coordinates"));
    const auto map_line = [&](bool on, bool has, bool term, const char* what, const char* sources, const char* colour) {
        e.push_back(on_off(on, what,
                           on     ? std::string("a draw has one (") + sources + "): it multiplies the " + colour + " colour"
                           : has  ? std::string("no ") + colour + " term reads it"
                           : term ? std::string("no draw has one (") + sources + ") with texture coordinates"
                                  : std::string("no ") + colour + " term"));
    };
    map_line(f.emission_map, list.features.emission_maps, f.emission, "emission texture", "glTF emissiveTexture, OBJ map_Ke",
             "emission");
    map_line(f.specular_map, list.features.specular_maps, f.specular, "specular texture", "OBJ map_Ks", "specular");
    map_line(f.ambient_map, list.features.ambient_maps, ambient, "ambient texture", "OBJ map_Ka other than map_Kd", "ambient");
    return out;
}

void keep_material_layout(ShaderFeatures& f, const ShaderFeatures& up) {
    f.normal_output = up.normal_output;  // of the target
    const bool up_ambient = up.ambient || up.light_ambient;
    f.ambient = f.ambient && up_ambient;
    f.light_ambient = f.light_ambient && up_ambient;
    f.diffuse = f.diffuse && up.diffuse;
    f.specular = f.specular && up.specular;
    f.emission = f.emission && up.emission;
    f.phong = f.phong && f.specular;
    f.local_viewer = f.local_viewer && f.specular;
    f.world_position = !info(f.variant).per_vertex && (f.point + f.spot > 0 || f.local_viewer);
    f.material_buffer = up.material_buffer;
    f.vertex_color = up.vertex_color;  // the uploaded streams
    f.texture = up.texture;
    // A map goes with its term (its set is bound per draw, numbered by what is on).
    f.emission_map = up.emission_map && f.emission;
    f.specular_map = up.specular_map && f.specular;
    f.ambient_map = up.ambient_map && (f.ambient || f.light_ambient);
    f.shared_ambient = up.shared_ambient;
    f.mat_stride = up.mat_stride;
    f.mat_ambient = up.mat_ambient;
    f.mat_diffuse = up.mat_diffuse;
    f.mat_specular = up.mat_specular;
    f.mat_emission = up.mat_emission;
}

void widen_to_all_terms(ShaderFeatures& f) {
    const VariantInfo& vi = info(f.variant);
    f.ambient = f.light_ambient = f.emission = f.attenuation = f.range = f.smooth_cone = true;
    f.diffuse = f.specular = f.local_viewer = vi.normals;  // without normals there is no n
    f.world_position = !vi.per_vertex;
    f.material_buffer = true;
    f.vertex_color = true;  // meshes without colours get white ones
    f.texture = true;       // draws without a texture read a white one
    f.emission_map = f.ambient_map = true;  // and without a map, white ones
    f.specular_map = vi.normals;
    f.shared_ambient = false;
    set_material_layout(f);
}

std::vector<uint32_t> specialization_constants(const ShaderFeatures& f, bool clamp_vertex_color) {
    const LightLayout l = light_layout(f);
    std::vector<uint32_t> c(LAMBERT_SC_COUNT, 0);
    c[LAMBERT_SC_DIRECTIONAL] = f.directional;
    c[LAMBERT_SC_POINT] = f.point;
    c[LAMBERT_SC_SPOT] = f.spot;
    c[LAMBERT_SC_AMBIENT] = f.ambient;
    c[LAMBERT_SC_LIGHT_AMBIENT] = f.light_ambient;
    c[LAMBERT_SC_DIFFUSE] = f.diffuse;
    c[LAMBERT_SC_SPECULAR] = f.specular;
    c[LAMBERT_SC_EMISSION] = f.emission;
    c[LAMBERT_SC_ATTENUATION] = f.attenuation;
    c[LAMBERT_SC_RANGE] = f.range;
    c[LAMBERT_SC_SMOOTH_CONE] = f.smooth_cone;
    c[LAMBERT_SC_PHONG] = f.phong;
    c[LAMBERT_SC_LOCAL_VIEWER] = f.local_viewer;
    c[LAMBERT_SC_DIR_STRIDE] = l.dir_stride;
    c[LAMBERT_SC_POINT_STRIDE] = l.point_stride;
    c[LAMBERT_SC_SPOT_STRIDE] = l.spot_stride;
    c[LAMBERT_SC_POINT_BASE] = f.directional * l.dir_stride;
    c[LAMBERT_SC_SPOT_BASE] = f.directional * l.dir_stride + f.point * l.point_stride;
    c[LAMBERT_SC_L_AMBIENT] = l.ambient;
    c[LAMBERT_SC_L_DIFFUSE] = l.diffuse;
    c[LAMBERT_SC_L_SPECULAR] = l.specular;
    c[LAMBERT_SC_L_ATTENUATION] = l.attenuation;
    c[LAMBERT_SC_L_SPOT] = l.spot;
    c[LAMBERT_SC_MAT_STRIDE] = f.mat_stride;
    c[LAMBERT_SC_MAT_AMBIENT] = f.mat_ambient;
    c[LAMBERT_SC_MAT_DIFFUSE] = f.mat_diffuse;
    c[LAMBERT_SC_MAT_SPECULAR] = f.mat_specular;
    c[LAMBERT_SC_MAT_EMISSION] = f.mat_emission;
    c[LAMBERT_SC_CLAMP_VERTEX_COLOR] = clamp_vertex_color;
    return c;
}

uint32_t push_constant_bytes(const ShaderFeatures& f) {
    if (info(f.variant).normal_matrix) return LAMBERT_PC_SIZE_FULL;
    return f.material_buffer ? LAMBERT_PC_SIZE_INDEX_NO_NORMAL : LAMBERT_PC_SIZE_NO_NORMAL;
}

ModulePair shader_modules(const ShaderFeatures& f) {
    const VariantInfo& vi = info(f.variant);
    std::map<std::string, int> common{{"MATERIALS", f.material_buffer ? 1 : 0},
                                      {"WORLD_POS", f.world_position ? 1 : 0},
                                      {"VERTEX_COLOR", f.vertex_color ? 1 : 0},
                                      {"TEXTURE", f.texture ? 1 : 0},
                                      {"SHADING", vi.per_vertex ? LAMBERT_SHADING_VERTEX : LAMBERT_SHADING_FRAGMENT}};
    std::map<std::string, int> vert = common, frag = common;
    vert["LIGHTING"] = vi.vertex_lighting;
    frag["LIGHTING"] = vi.fragment_lighting;
    if (vi.per_vertex) frag["MATERIALS"] = frag["VERTEX_COLOR"] = 0;  // the Gouraud fragment stage reads neither
    frag["NORMAL_OUT"] = f.normal_output ? 1 : 0;
    for (auto* stage : {&frag, &vert}) {  // per fragment, the vertex stage has no part in the maps
        if (stage == &vert && !vi.per_vertex) continue;
        (*stage)["EMISSION_MAP"] = f.emission_map ? 1 : 0;
        (*stage)["SPECULAR_MAP"] = f.specular_map ? 1 : 0;
        (*stage)["AMBIENT_MAP"] = f.ambient_map ? 1 : 0;
    }
    if (vi.per_vertex) vert["NORMAL_OUT"] = f.normal_output ? 1 : 0;  // Gouraud passes its unit normal on
    return {find_module("vert", vert), find_module("frag", frag)};
}

std::vector<PipelineShape> all_pipeline_shapes() {
    std::vector<PipelineShape> out;
    for (Variant v : kAllVariants)
        for (bool pos : {false, true})
            for (bool mat : {false, true})
                for (bool col : {false, true})
                    for (bool tex : {false, true}) {
                        if (pos && info(v).per_vertex) continue;  // shaded per vertex: nothing to pass on
                        ShaderFeatures f;
                        f.variant = v;
                        f.world_position = pos;
                        f.material_buffer = mat;
                        f.vertex_color = col;
                        f.texture = tex;
                        std::string label = info(v).name;
                        if (pos) label += "+position";
                        if (mat) label += "+materials";
                        if (col) label += "+colours";
                        if (tex) label += "+texture";
                        out.push_back({f, shader_modules(f), push_constant_bytes(f), label});
                    }
    const std::size_t unmapped = out.size();
    for (std::size_t i = 0; i < unmapped; ++i) {  // with the materials buffer and a texture, the other maps
        const ShaderFeatures base = out[i].features;
        if (!base.material_buffer || !base.texture) continue;
        for (int maps = 1; maps < 8; ++maps) {
            PipelineShape s = out[i];
            s.features.emission_map = maps & 1;
            s.features.specular_map = maps & 2;
            s.features.ambient_map = maps & 4;
            if (s.features.specular_map && !info(base.variant).normals) continue;
            if (s.features.emission_map) s.label += "+emission";
            if (s.features.specular_map) s.label += "+specular";
            if (s.features.ambient_map) s.label += "+ambient";
            s.modules = shader_modules(s.features);
            out.push_back(std::move(s));
        }
    }
    const std::size_t plain = out.size();
    for (std::size_t i = 0; i < plain; ++i) {  // the same shapes with the normal output, where there is a normal
        if (!info(out[i].features.variant).normals) continue;
        PipelineShape s = out[i];
        s.features.normal_output = true;
        s.modules = shader_modules(s.features);
        s.label += "+normals";
        out.push_back(std::move(s));
    }
    return out;
}

std::vector<TextureMap> texture_sets(const ShaderFeatures& f) {
    std::vector<TextureMap> sets;
    if (!f.texture) return sets;
    sets.push_back(TextureMap::Base);
    if (f.emission_map) sets.push_back(TextureMap::Emission);
    if (f.specular_map) sets.push_back(TextureMap::Specular);
    if (f.ambient_map) sets.push_back(TextureMap::Ambient);
    return sets;
}

int32_t map_texture(const Draw& d, TextureMap map) {
    switch (map) {
        case TextureMap::Base: return d.base_texture;
        case TextureMap::Emission: return d.emission_texture;
        case TextureMap::Specular: return d.specular_texture;
        case TextureMap::Ambient: return d.ambient_texture;
    }
    return -1;
}

std::size_t max_light_vec4s(std::size_t lights) { return std::max<std::size_t>(lights, 1) * 7; }

std::vector<glm::vec4> pack_lights(const Lighting& lighting, const ShaderFeatures& f, const Camera& camera) {
    const LightLayout lay = light_layout(f);
    std::vector<glm::vec4> out;
    for (LightType kind : {LightType::Directional, LightType::Point, LightType::Spot}) {
        const uint32_t stride = kind == LightType::Directional ? lay.dir_stride
                                : kind == LightType::Point     ? lay.point_stride
                                                               : lay.spot_stride;
        for (const Light& l : lighting.lights) {
            if (l.type != kind) continue;
            const std::size_t rec = out.size();
            out.resize(rec + stride, glm::vec4(0.0f));
            out[rec] = kind == LightType::Directional ? v4(unit_or_zero(l.direction)) : v4(l.position - camera.eye);
            if (f.light_ambient) out[rec + lay.ambient] = v4(l.ambient);
            if (f.diffuse) out[rec + lay.diffuse] = v4(l.diffuse);
            if (f.specular) out[rec + lay.specular] = v4(l.specular);
            if (kind == LightType::Directional) continue;
            if (f.attenuation || f.range)
                out[rec + lay.attenuation] = v4(l.attenuation, std::isfinite(l.range) ? 1.0 / l.range : 0.0);
            if (kind != LightType::Spot) continue;
            // GL: cutoff 180 is no cone at all, whatever the exponent (cos -2: every t passes, x^0 = 1).
            const bool cone = l.spot_cutoff != 180.0;
            out[rec + lay.spot] = v4(unit_or_zero(l.spot_direction), cone ? cos_degrees(l.spot_cutoff) : -2.0);
            double scale = 0.0, offset = 1.0;  // no smooth edge: clamp(t * 0 + 1) = 1
            if (l.spot_inner_cutoff < l.spot_cutoff) {
                const double co = cos_degrees(l.spot_cutoff), ci = cos_degrees(l.spot_inner_cutoff);
                scale = 1.0 / (ci - co);
                offset = -co * scale;
            }
            out[rec + lay.spot + 1] = glm::vec4(static_cast<float>(cone ? l.spot_exponent : 0.0), static_cast<float>(scale),
                                                static_cast<float>(offset), 0.0f);
        }
    }
    if (out.empty()) out.push_back(glm::vec4(0.0f));  // a buffer is never empty
    return out;
}

MaterialTable material_table(const DrawList& draws) {
    MaterialTable t;
    std::map<std::array<double, 14>, uint32_t> seen;
    for (const PreparedDraw& d : draws.draws) {
        const Material& m = d.draw.material;
        // The base texture multiplies the ambient colour (white where the draw has none), unless the
        // draw keeps it untextured or gives it a texture of its own.
        const bool tints = d.draw.ambient_texture < 0 && (d.draw.base_texture < 0 || d.draw.texture_tints_ambient);
        const std::array<double, 14> key{m.ambient.r,  m.ambient.g,  m.ambient.b,  m.diffuse.r,  m.diffuse.g,
                                         m.diffuse.b,  m.specular.r, m.specular.g, m.specular.b, m.emission.r,
                                         m.emission.g, m.emission.b, m.shininess,  tints ? 1.0 : 0.0};
        const auto [it, added] = seen.emplace(key, static_cast<uint32_t>(t.materials.size()));
        if (added) {
            t.materials.push_back(m);
            t.ambient_textured.push_back(tints ? 1 : 0);
        }
        t.draw_material.push_back(it->second);
    }
    return t;
}

std::vector<glm::vec4> pack_materials(const MaterialTable& table, const ShaderFeatures& f) {
    const std::vector<Material>& materials = table.materials;
    std::vector<glm::vec4> out(std::max<std::size_t>(materials.size(), 1) * f.mat_stride, glm::vec4(0.0f));
    const bool ambient = f.ambient || f.light_ambient;
    for (std::size_t i = 0; i < materials.size(); ++i) {
        const Material& m = materials[i];
        const std::size_t rec = i * f.mat_stride;
        const double tints = f.texture && i < table.ambient_textured.size() && table.ambient_textured[i] ? 1.0 : 0.0;
        if (f.diffuse || ambient)
            out[rec + f.mat_diffuse] = v4(f.diffuse ? m.diffuse : m.ambient, f.mat_ambient == f.mat_diffuse ? tints : 0.0);
        if (ambient && !f.shared_ambient) out[rec + f.mat_ambient] = v4(m.ambient, tints);
        if (f.specular) out[rec + f.mat_specular] = v4(m.specular, m.shininess);
        if (f.emission) out[rec + f.mat_emission] = v4(m.emission);
    }
    return out;
}

}  // namespace lambert
