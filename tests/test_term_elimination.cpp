// A term the scene does not use costs no shader work. Each term is a specialization constant
// (shaders/interface.glsl); here the embedded SPIR-V is specialized with the constants the
// renderer would pass for a scene (SPIRV-Tools: set the defaults, freeze them, optimize, as a
// driver's compiler does) and the result is searched for the instructions only that term needs:
// Pow (GLSL.std.450 26) for a highlight or a spot exponent, Length (66) for a positioned light,
// InverseSqrt (32) per normalized vector. The interface is checked on the module itself: no
// normal input where no term reads one. Each check has its control: the same search on a scene
// that uses the term finds it.
#include <algorithm>
#include <map>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include <gtest/gtest.h>
#include <spirv-tools/optimizer.hpp>

#include <lambert/embedded_shaders.hpp>
#include "render/gpu_interface.hpp"
#include "render/shader_features.hpp"
#include "scene/draw_list.hpp"
#include "scene/procedural.hpp"
#include "support/import_util.hpp"

namespace lambert {
namespace {

constexpr uint32_t kOpExtInst = 12, kOpDecorate = 71, kOpVariable = 59;
constexpr uint32_t kDecorationLocation = 30, kStorageInput = 1;
constexpr uint32_t kPow = 26, kInverseSqrt = 32, kLength = 66;

bool is_bool_constant(uint32_t id) {
    return (id >= LAMBERT_SC_AMBIENT && id <= LAMBERT_SC_LOCAL_VIEWER) || id == LAMBERT_SC_CLAMP_VERTEX_COLOR;
}

std::vector<uint32_t> specialize(std::span<const uint32_t> words, const std::vector<uint32_t>& constants) {
    std::unordered_map<uint32_t, std::string> values;
    for (uint32_t id = 0; id < constants.size(); ++id)
        values[id] = is_bool_constant(id) ? (constants[id] ? "true" : "false") : std::to_string(constants[id]);
    spvtools::Optimizer opt(SPV_ENV_VULKAN_1_3);
    opt.RegisterPass(spvtools::CreateSetSpecConstantDefaultValuePass(values));
    opt.RegisterPass(spvtools::CreateFreezeSpecConstantValuePass());
    opt.RegisterPerformancePasses();
    std::vector<uint32_t> out;
    EXPECT_TRUE(opt.Run(words.data(), words.size(), &out));
    return out;
}

// Calls to each GLSL.std.450 instruction in the module.
std::map<uint32_t, int> ext_insts(const std::vector<uint32_t>& m) {
    std::map<uint32_t, int> n;
    for (std::size_t i = 5; i < m.size();) {
        const uint32_t count = m[i] >> 16, op = m[i] & 0xffff;
        if (count == 0) break;
        if (op == kOpExtInst && count >= 5) ++n[m[i + 4]];
        i += count;
    }
    return n;
}

// Locations of the module's variables of a storage class (Input, or Output).
std::vector<uint32_t> variable_locations(std::span<const uint32_t> m, uint32_t storage);

// Locations of the module's Input variables.
std::vector<uint32_t> input_locations(std::span<const uint32_t> m) { return variable_locations(m, kStorageInput); }

std::vector<uint32_t> variable_locations(std::span<const uint32_t> m, uint32_t storage) {
    std::map<uint32_t, uint32_t> location;  // id -> location
    std::vector<uint32_t> inputs;
    for (std::size_t i = 5; i < m.size();) {
        const uint32_t count = m[i] >> 16, op = m[i] & 0xffff;
        if (count == 0) break;
        if (op == kOpDecorate && count >= 4 && m[i + 2] == kDecorationLocation) location[m[i + 1]] = m[i + 3];
        if (op == kOpVariable && count >= 4 && m[i + 3] == storage) inputs.push_back(m[i + 2]);
        i += count;
    }
    std::vector<uint32_t> out;
    for (uint32_t id : inputs)
        if (location.count(id)) out.push_back(location[id]);
    return out;
}

Scene sphere_scene(const Material& m, const Lighting& l) {
    Scene s;
    s.meshes.push_back(make_sphere(16, 8));
    s.draws.push_back({0, glm::dmat4(1.0), m, false});
    s.lighting = l;
    return s;
}

Lighting directional() {
    Lighting l;
    l.lights.push_back(Light::directional({0.0, 1.0, 1.0}, {0.8, 0.8, 0.8}));
    return l;
}

struct Specialized {
    ShaderFeatures features;
    std::vector<uint32_t> vertex, fragment;
};

Specialized build(const Scene& s, std::optional<Variant> force = std::nullopt) {
    const ShaderFeatures f = choose_features(prepare_draws(s), s.lighting, force).features;
    const ModulePair names = shader_modules(f);
    const std::vector<uint32_t> c = specialization_constants(f, true);
    return {f, specialize(embedded_spirv(names.vertex), c), specialize(embedded_spirv(names.fragment), c)};
}

Material shiny() {
    Material m = Material::colored({0.6, 0.5, 0.4});
    m.specular = {0.5, 0.5, 0.5};
    m.shininess = 32.0;
    return m;
}

TEST(TermElimination, NoSpecularMeansNoPowAndNoViewVector) {
    const Specialized lecture = build(sphere_scene(Material::colored({0.6, 0.5, 0.4}), directional()));
    EXPECT_EQ(ext_insts(lecture.fragment)[kPow], 0);
    EXPECT_EQ(ext_insts(lecture.fragment)[kInverseSqrt], 1);  // the normal's renormalization only
    const Specialized specular = build(sphere_scene(shiny(), directional()));
    EXPECT_GE(ext_insts(specular.fragment)[kPow], 1);
    EXPECT_GE(ext_insts(specular.fragment)[kInverseSqrt], 3);  // n, v = normalize(-p) and h
}

TEST(TermElimination, NoPositionedLightMeansNoDistance) {
    const Specialized lecture = build(sphere_scene(shiny(), directional()));
    EXPECT_EQ(ext_insts(lecture.fragment)[kLength], 0);
    Lighting l;
    Light p;
    p.type = LightType::Point;
    p.position = {1.0, 2.0, 3.0};
    l.lights.push_back(p);
    const Specialized point = build(sphere_scene(shiny(), l));
    EXPECT_GE(ext_insts(point.fragment)[kLength], 1);
}

TEST(TermElimination, LightsAreUnrolledByKind) {
    // Three directional lights: the loop has a constant trip count and is unrolled into three
    // diffuse terms; no instruction of the point or spot loops survives.
    Lighting l = directional();
    l.lights.push_back(Light::directional({1.0, 0.0, 1.0}, {0.3, 0.3, 0.3}));
    l.lights.push_back(Light::directional({-1.0, 0.0, 1.0}, {0.3, 0.3, 0.3}));
    const Specialized three = build(sphere_scene(Material::colored({0.6, 0.5, 0.4}), l));
    EXPECT_EQ(three.features.directional, 3u);
    EXPECT_EQ(ext_insts(three.fragment)[kLength], 0);
    EXPECT_EQ(ext_insts(three.fragment)[kPow], 0);
}

TEST(TermElimination, AmbientOnlyReadsNoNormal) {
    Lighting none;
    const Scene s = sphere_scene(Material::colored({0.6, 0.5, 0.4}), none);
    const ShaderFeatures f = choose_features(prepare_draws(s), s.lighting, std::nullopt).features;
    EXPECT_EQ(f.variant, Variant::Ambient);
    const ModulePair names = shader_modules(f);
    EXPECT_EQ(input_locations(embedded_spirv(names.vertex)), std::vector<uint32_t>{LAMBERT_ATTR_POSITION});
    EXPECT_TRUE(input_locations(embedded_spirv(names.fragment)).empty());
    EXPECT_EQ(push_constant_bytes(f), uint32_t{LAMBERT_PC_SIZE_NO_NORMAL});
    // Control: a lit scene's vertex stage reads the normal.
    const ShaderFeatures lit = choose_features(prepare_draws(sphere_scene(shiny(), directional())), directional(), std::nullopt).features;
    const std::vector<uint32_t> lit_inputs = input_locations(embedded_spirv(shader_modules(lit).vertex));
    EXPECT_EQ(lit_inputs.size(), 2u);
}

// The normal output (NORMAL_OUT) only where the target has normal channels: otherwise the
// fragment module's one output is the colour at location 0, and there is no bit cast (the
// normal's floatBitsToUint); per vertex, the vertex module passes no unit normal on either.
// Control: the same scenes with normal channels write location LAMBERT_NORMAL_ATTACHMENT.
TEST(TermElimination, NormalOutputOnlyWithNormalChannels) {
    constexpr uint32_t kStorageOutput = 3, kOpBitcast = 124;
    const auto bitcasts = [](const std::vector<uint32_t>& m) {
        int n = 0;
        for (std::size_t i = 5; i < m.size();) {
            const uint32_t count = m[i] >> 16, op = m[i] & 0xffff;
            if (count == 0) break;
            n += op == kOpBitcast ? 1 : 0;
            i += count;
        }
        return n;
    };
    const auto sorted = [](std::vector<uint32_t> v) {
        std::sort(v.begin(), v.end());
        return v;
    };
    Lighting none;
    for (const Scene& s : {sphere_scene(Material::colored({0.6, 0.5, 0.4}), directional()), sphere_scene(shiny(), directional()),
                           sphere_scene(Material::colored({0.6, 0.5, 0.4}), none)})
        for (const std::optional<Variant> v : {std::optional<Variant>(), std::optional<Variant>(Variant::Gouraud)}) {
            const bool gouraud = v.has_value();
            SCOPED_TRACE(gouraud ? "gouraud" : "per fragment");
            const DrawList draws = prepare_draws(s);
            const ShaderFeatures plain = choose_features(draws, s.lighting, v).features;
            EXPECT_FALSE(plain.normal_output);
            const std::vector<uint32_t> c = specialization_constants(plain, true);
            const std::vector<uint32_t> frag = specialize(embedded_spirv(shader_modules(plain).fragment), c);
            const std::vector<uint32_t> vert = specialize(embedded_spirv(shader_modules(plain).vertex), c);
            EXPECT_EQ(variable_locations(frag, kStorageOutput), std::vector<uint32_t>{0});
            EXPECT_EQ(bitcasts(frag), 0);
            const std::vector<uint32_t> vert_out = variable_locations(vert, kStorageOutput);
            EXPECT_EQ(std::count(vert_out.begin(), vert_out.end(), uint32_t(LAMBERT_VARYING_SHADING_NORMAL)), 0);

            const ShaderFeatures with = choose_features(draws, s.lighting, v, true).features;
            EXPECT_TRUE(with.normal_output);
            EXPECT_TRUE(info(with.variant).normals);  // the ambient scene gets a normal to write
            EXPECT_EQ(with.diffuse, plain.diffuse);   // and no term it did not have
            EXPECT_EQ(with.specular, plain.specular);
            const std::vector<uint32_t> wc = specialization_constants(with, true);
            const std::vector<uint32_t> wfrag = specialize(embedded_spirv(shader_modules(with).fragment), wc);
            const std::vector<uint32_t> wvert = specialize(embedded_spirv(shader_modules(with).vertex), wc);
            EXPECT_EQ(sorted(variable_locations(wfrag, kStorageOutput)), (std::vector<uint32_t>{0, LAMBERT_NORMAL_ATTACHMENT}));
            EXPECT_GE(bitcasts(wfrag), 1);
            const std::vector<uint32_t> wvert_out = variable_locations(wvert, kStorageOutput);
            EXPECT_EQ(std::count(wvert_out.begin(), wvert_out.end(), uint32_t(LAMBERT_VARYING_SHADING_NORMAL)),
                      gouraud ? 1 : 0);
        }
    // A forced variant without normals cannot write them.
    const Scene s = sphere_scene(Material::colored({0.6, 0.5, 0.4}), directional());
    EXPECT_THROW(choose_features(prepare_draws(s), s.lighting, Variant::Ambient, true), std::invalid_argument);
}

TEST(TermElimination, ThePositionVaryingOnlyWhenATermNeedsIt) {
    const ShaderFeatures lecture = build(sphere_scene(Material::colored({0.6, 0.5, 0.4}), directional())).features;
    EXPECT_FALSE(lecture.world_position);
    EXPECT_EQ(input_locations(embedded_spirv(shader_modules(lecture).fragment)), std::vector<uint32_t>{0});  // the normal
    const ShaderFeatures specular = build(sphere_scene(shiny(), directional())).features;
    EXPECT_TRUE(specular.world_position);  // local viewer: v = normalize(eye - P)
    EXPECT_EQ(input_locations(embedded_spirv(shader_modules(specular).fragment)).size(), 2u);
    Lighting infinite = directional();
    infinite.viewer = ViewerModel::Infinite;
    EXPECT_FALSE(build(sphere_scene(shiny(), infinite)).features.world_position);
}

TEST(TermElimination, TheMaterialsBufferOnlyWhenOneColourIsNotEnough) {
    EXPECT_FALSE(build(sphere_scene(Material::colored({0.6, 0.5, 0.4}), directional())).features.material_buffer);
    const ShaderFeatures f = build(sphere_scene(shiny(), directional())).features;
    EXPECT_TRUE(f.material_buffer);
    EXPECT_EQ(f.mat_stride, 2u);  // diffuse (= ambient) and specular: no emission slot
    Material m = Material::colored({0.6, 0.5, 0.4});
    m.ambient = {0.1, 0.2, 0.3};
    const ShaderFeatures two = build(sphere_scene(m, directional())).features;
    EXPECT_TRUE(two.material_buffer);
    EXPECT_EQ(two.mat_stride, 2u);  // ambient and diffuse, nothing else
}

TEST(TermElimination, VertexColoursOnlyWhenAMeshHasThem) {
    // Without COLOR_0 no colour stream and no varying: the modules have no input at their
    // locations (and so no instruction that tints).
    const Scene plain = sphere_scene(Material::colored({0.6, 0.5, 0.4}), directional());
    const ShaderFeatures f = build(plain).features;
    EXPECT_FALSE(f.vertex_color);
    EXPECT_EQ(input_locations(embedded_spirv(shader_modules(f).vertex)),
              (std::vector<uint32_t>{LAMBERT_ATTR_POSITION, LAMBERT_ATTR_NORMAL}));
    EXPECT_EQ(input_locations(embedded_spirv(shader_modules(f).fragment)), std::vector<uint32_t>{0});
    // Control: the same sphere with a colour per vertex reads the stream and passes it on.
    Scene coloured = plain;
    coloured.meshes[0].colors.assign(coloured.meshes[0].positions.size(), glm::vec3(0.5f, 0.25f, 1.0f));
    const ShaderFeatures c = build(coloured).features;
    EXPECT_TRUE(c.vertex_color);
    std::vector<uint32_t> vert = input_locations(embedded_spirv(shader_modules(c).vertex));
    std::sort(vert.begin(), vert.end());
    EXPECT_EQ(vert, (std::vector<uint32_t>{LAMBERT_ATTR_POSITION, LAMBERT_ATTR_NORMAL, LAMBERT_ATTR_COLOR}));
    std::vector<uint32_t> frag = input_locations(embedded_spirv(shader_modules(c).fragment));
    std::sort(frag.begin(), frag.end());
    EXPECT_EQ(frag, (std::vector<uint32_t>{0, LAMBERT_VARYING_COLOR}));
}

// Counts of what a texture costs in a module: sampled-image variables (UniformConstant storage,
// the combined image sampler of set LAMBERT_TEXTURE_SET), descriptors decorated with that set,
// and image sample instructions.
struct TextureUse {
    int sampler_variables = 0, texture_set_decorations = 0, samples = 0;
};
TextureUse texture_use(std::span<const uint32_t> m) {
    constexpr uint32_t kStorageUniformConstant = 0, kDecorationDescriptorSet = 34;
    constexpr uint32_t kOpImageSampleImplicitLod = 87, kOpImageSampleExplicitLod = 88;
    TextureUse u;
    for (std::size_t i = 5; i < m.size();) {
        const uint32_t count = m[i] >> 16, op = m[i] & 0xffff;
        if (count == 0) break;
        if (op == kOpVariable && count >= 4 && m[i + 3] == kStorageUniformConstant) ++u.sampler_variables;
        if (op == kOpDecorate && count >= 4 && m[i + 2] == kDecorationDescriptorSet && m[i + 3] == LAMBERT_TEXTURE_SET)
            ++u.texture_set_decorations;
        if (op == kOpImageSampleImplicitLod || op == kOpImageSampleExplicitLod) ++u.samples;
        i += count;
    }
    return u;
}

Scene textured(Scene s) {
    s.meshes[0].uvs.assign(s.meshes[0].positions.size(), glm::vec2(0.25f, 0.75f));
    s.images.push_back({"white", std::make_shared<const RgbaImage>(RgbaImage{1, 1, {255, 255, 255, 255}})});
    s.textures.push_back(Texture{});
    s.draws[0].base_texture = 0;
    return s;
}

TEST(TermElimination, TexturesOnlyWhenADrawHasOneWithTextureCoordinates) {
    // Without a texture: no UV stream, no UV varying, no sampler, no descriptor of the texture
    // set and no sample instruction, per fragment and per vertex.
    const Scene plain = sphere_scene(Material::colored({0.6, 0.5, 0.4}), directional());
    for (const std::optional<Variant> v : {std::optional<Variant>(), std::optional<Variant>(Variant::Gouraud)}) {
        SCOPED_TRACE(v ? "gouraud" : "per fragment");
        const Specialized p = build(plain, v);
        EXPECT_FALSE(p.features.texture);
        const std::vector<uint32_t> vert = input_locations(p.vertex), frag = input_locations(p.fragment);
        EXPECT_EQ(std::count(vert.begin(), vert.end(), uint32_t(LAMBERT_ATTR_UV)), 0);
        EXPECT_EQ(std::count(frag.begin(), frag.end(), uint32_t(LAMBERT_VARYING_UV)), 0);
        const TextureUse u = texture_use(p.fragment);
        EXPECT_EQ(u.sampler_variables, 0);
        EXPECT_EQ(u.texture_set_decorations, 0);
        EXPECT_EQ(u.samples, 0);
        // Control: the same sphere with a texture and texture coordinates reads both.
        const Specialized t = build(textured(plain), v);
        EXPECT_TRUE(t.features.texture);
        const std::vector<uint32_t> tvert = input_locations(t.vertex), tfrag = input_locations(t.fragment);
        EXPECT_EQ(std::count(tvert.begin(), tvert.end(), uint32_t(LAMBERT_ATTR_UV)), 1);
        EXPECT_EQ(std::count(tfrag.begin(), tfrag.end(), uint32_t(LAMBERT_VARYING_UV)), 1);
        const TextureUse tu = texture_use(t.fragment);
        EXPECT_EQ(tu.sampler_variables, 1);
        EXPECT_EQ(tu.texture_set_decorations, 1);
        EXPECT_GE(tu.samples, 1);
    }
    // A texture on a mesh without texture coordinates is not read either.
    Scene no_uvs = textured(plain);
    no_uvs.meshes[0].uvs.clear();
    EXPECT_FALSE(build(no_uvs).features.texture);
}

TEST(TermElimination, AnObjReadsTextureCoordinatesOnlyWithAMapKd) {
    // The same quad with `vt` lines, its material without and with a map_Kd: only the second has a
    // UV stream, a sampler, the texture set and a fetch (OBJ maps use the TEXTURE feature).
    for (const bool map : {false, true}) {
        SCOPED_TRACE(map ? "map_Kd" : "no map");
        test::TempDir dir;
        dir.write("texels.png", test::read_text(std::string(LAMBERT_SOURCE_DIR) + "/tests/data/obj-textures/texels.png"));
        dir.write("q.mtl", std::string("newmtl m\nKd 0.8 0.7 0.6\n") + (map ? "map_Kd texels.png\n" : ""));
        Scene s = test::load(dir.write("q.obj", "mtllib q.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\n"
                                                "usemtl m\nf 1/1 2/2 3/3\n"));
        s.lighting = directional();
        const Specialized p = build(s);
        EXPECT_EQ(p.features.texture, map);
        const std::vector<uint32_t> vert = input_locations(p.vertex);
        EXPECT_EQ(std::count(vert.begin(), vert.end(), uint32_t(LAMBERT_ATTR_UV)), map ? 1 : 0);
        const TextureUse u = texture_use(p.fragment);
        EXPECT_EQ(u.sampler_variables, map ? 1 : 0);
        EXPECT_EQ(u.texture_set_decorations, map ? 1 : 0);
        EXPECT_EQ(u.samples >= 1, map);
        EXPECT_EQ(s.meshes[0].uvs.empty(), !map);
    }
}

// Descriptors decorated with descriptor set `set`.
int set_decorations(std::span<const uint32_t> m, uint32_t set) {
    constexpr uint32_t kDecorationDescriptorSet = 34;
    int n = 0;
    for (std::size_t i = 5; i < m.size();) {
        const uint32_t count = m[i] >> 16, op = m[i] & 0xffff;
        if (count == 0) break;
        if (op == kOpDecorate && count >= 4 && m[i + 2] == kDecorationDescriptorSet && m[i + 3] == set) ++n;
        i += count;
    }
    return n;
}

TEST(TermElimination, EachOtherMapOnlyWhereADrawHasOne) {
    // A textured, lit, shiny, emitting sphere whose ambient colour is its own: without another map
    // one sampler (set 1) and no set after it; each of the emission, specular and ambient maps adds
    // one sampler and the next set, and per vertex its varyings; all three, sets 1 to 4.
    Material m = shiny();
    m.ambient = {0.3, 0.2, 0.1};
    m.emission = {0.1, 0.2, 0.3};
    Lighting l = directional();
    l.ambient = {0.2, 0.2, 0.2};
    const Scene base = textured(sphere_scene(m, l));
    const auto with = [&](int which) {
        Scene s = base;
        if (which & 1) s.draws[0].emission_texture = 0;
        if (which & 2) s.draws[0].specular_texture = 0;
        if (which & 4) s.draws[0].ambient_texture = 0;
        return s;
    };
    for (const std::optional<Variant> v : {std::optional<Variant>(), std::optional<Variant>(Variant::Gouraud)}) {
        SCOPED_TRACE(v ? "gouraud" : "per fragment");
        for (const int which : {0, 1, 2, 4, 7}) {
            SCOPED_TRACE("maps " + std::to_string(which));
            const Specialized p = build(with(which), v);
            const int maps = (which & 1) + ((which >> 1) & 1) + ((which >> 2) & 1);
            EXPECT_TRUE(p.features.texture);
            EXPECT_EQ(p.features.emission_map, (which & 1) != 0);
            EXPECT_EQ(p.features.specular_map, (which & 2) != 0);
            EXPECT_EQ(p.features.ambient_map, (which & 4) != 0);
            EXPECT_EQ(texture_sets(p.features).size(), std::size_t(1 + maps));
            const TextureUse u = texture_use(p.fragment);
            EXPECT_EQ(u.sampler_variables, 1 + maps);
            EXPECT_GE(u.samples, 1 + maps);
            for (uint32_t set = LAMBERT_TEXTURE_SET; set <= LAMBERT_TEXTURE_SET + 3; ++set)
                EXPECT_EQ(set_decorations(p.fragment, set), set <= uint32_t(LAMBERT_TEXTURE_SET + maps) ? 1 : 0) << "set " << set;
            if (!v) continue;
            const std::vector<uint32_t> frag = input_locations(p.fragment);
            const auto has = [&](uint32_t loc) { return std::count(frag.begin(), frag.end(), loc) == 1; };
            EXPECT_EQ(has(LAMBERT_VARYING_EMISSION), (which & 1) != 0);
            EXPECT_EQ(has(LAMBERT_VARYING_SPECULAR_FRONT) && has(LAMBERT_VARYING_SPECULAR_BACK), (which & 2) != 0);
            EXPECT_EQ(has(LAMBERT_VARYING_AMBIENT_FRONT) && has(LAMBERT_VARYING_AMBIENT_BACK), (which & 4) != 0);
        }
    }
    // A map whose colour is black, or on a mesh without texture coordinates, is not read: here
    // beside a second draw that emits untextured (so the emission term is live).
    Scene black = with(1);
    black.draws.push_back(black.draws[0]);
    black.draws[0].material.emission = glm::dvec3(0.0);
    black.draws[1].emission_texture = -1;
    const Specialized b = build(black);
    EXPECT_TRUE(b.features.emission);
    EXPECT_FALSE(b.features.emission_map);
    Scene control = black;  // its control: the same with the first draw emitting
    control.draws[0].material.emission = glm::dvec3(0.1);
    EXPECT_TRUE(build(control).features.emission_map);
    Scene no_uvs = with(7);
    no_uvs.meshes[0].uvs.clear();
    const Specialized n = build(no_uvs);
    EXPECT_FALSE(n.features.texture || n.features.emission_map || n.features.specular_map || n.features.ambient_map);
    EXPECT_EQ(texture_use(n.fragment).sampler_variables, 0);
}

}  // namespace
}  // namespace lambert
