// The other texture maps on the GPU against the analytic texel lookup (support/texel_lookup.hpp):
// the emission texture (glTF emissiveTexture, OBJ map_Ke), the specular texture (OBJ map_Ks) and
// an ambient texture of its own (OBJ map_Ka other than map_Kd), each multiplying its colour, read
// at the same texture coordinates as the base colour texture. The quad and its coordinates are
// those of test_textures.cpp (u = U0 + SU (x + 1) / 2, v = V0 + SV (1 - y) / 2); each map is
// another small image with its own texels, so a map read from the wrong set or at the wrong place
// shows. Expected: the texels decoded by sRGB's formula, filtered bilinearly, multiplied into the
// material, which the double reference (math/reference.cpp) shades. ±1 LSB on every pixel whose
// 3x3 neighbourhood lies on the quad, per fragment and per vertex (Gouraud: the flat quad under
// an infinite viewer shades the same at every vertex, so the per-vertex parts are exact).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "math/reference.hpp"
#include "render/shader_features.hpp"
#include "scene/draw_list.hpp"
#include "scene/procedural.hpp"
#include "support/gpu_fixture.hpp"
#include "support/quad_point.hpp"
#include "support/texel_lookup.hpp"

namespace lambert {
namespace {

using test::GpuTest;

constexpr Extent kSize{64, 64};
constexpr double kU0 = -0.8, kSu = 2.6, kV0 = -0.45, kSv = 2.3;  // beyond [0, 1] both ways
// Three images of sRGB codes: the base colour (4x3), and two maps (3x2, 2x3) whose texels differ
// from it everywhere.
constexpr int kBaseW = 4, kBaseH = 3, kMapW = 3, kMapH = 2, kMap2W = 2, kMap2H = 3;
const uint8_t kBase[kBaseH][kBaseW][3] = {
    {{255, 10, 128}, {40, 200, 90}, {128, 128, 128}, {230, 60, 20}},
    {{0, 90, 255}, {180, 250, 5}, {70, 30, 160}, {255, 255, 255}},
    {{100, 0, 60}, {20, 140, 220}, {210, 170, 40}, {60, 60, 250}},
};
const uint8_t kMap[kMapH][kMapW][3] = {
    {{250, 200, 30}, {15, 90, 240}, {160, 60, 200}},
    {{90, 255, 120}, {220, 30, 70}, {5, 180, 180}},
};
const uint8_t kMap2[kMap2H][kMap2W][3] = {
    {{30, 240, 160}, {200, 100, 0}},
    {{120, 20, 250}, {255, 255, 60}},
    {{70, 170, 40}, {10, 60, 130}},
};

template <int W, int H>
RgbaImage image_of(const uint8_t (&texels)[H][W][3]) {
    RgbaImage img{uint32_t(W), uint32_t(H), std::vector<uint8_t>(std::size_t(4 * W * H), 255)};
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            for (int c = 0; c < 3; ++c) img.pixels[std::size_t(4 * (y * W + x) + c)] = texels[y][x][c];
    return img;
}

TextureSampler linear_repeat() {
    TextureSampler s;
    s.mag = s.min = TextureFilter::Linear;
    s.mipmaps = false;
    return s;
}

// Which image each map of the quad's draw reads: -1 none, 0 the base image, 1 kMap, 2 kMap2.
struct Maps {
    int base = -1, emission = -1, specular = -1, ambient = -1;
};

// A quad with uvs, the three images as textures 0, 1, 2, and the draw's maps as `maps` says.
// Lit: scene ambient 0.2 and one white-ish directional light (with specular); unlit: no light,
// no ambient, so that only the emission is drawn.
Scene quad(const Material& m, const Maps& maps, bool lit) {
    Scene s;
    s.name = "mapped quad";
    Mesh q = make_quad();
    for (const glm::vec3& p : q.positions)
        q.uvs.emplace_back(float(kU0 + kSu * (p.x + 1.0) / 2.0), float(kV0 + kSv * (1.0 - p.y) / 2.0));
    s.meshes.push_back(q);
    s.images.push_back({"base", std::make_shared<const RgbaImage>(image_of(kBase))});
    s.images.push_back({"map", std::make_shared<const RgbaImage>(image_of(kMap))});
    s.images.push_back({"map2", std::make_shared<const RgbaImage>(image_of(kMap2))});
    for (uint32_t i = 0; i < 3; ++i) s.textures.push_back({i, linear_repeat()});
    Draw d{0, glm::dmat4(1.0), m, false};
    d.base_texture = maps.base;
    d.emission_texture = maps.emission;
    d.specular_texture = maps.specular;
    d.ambient_texture = maps.ambient;
    d.texture_tints_ambient = maps.ambient < 0;
    s.draws.push_back(d);
    s.lighting.lights.clear();
    s.lighting.ambient = {0.0, 0.0, 0.0};
    s.lighting.viewer = ViewerModel::Infinite;
    if (lit) {
        s.lighting.ambient = {0.2, 0.2, 0.2};
        Light l = Light::directional({0.3, 0.4, 1.0}, {0.9, 0.85, 0.8});
        l.specular = {1.0, 0.95, 0.9};
        s.lighting.lights.push_back(l);
    }
    s.camera.eye = {0.0, 0.0, 3.0};
    s.camera.z_near = 0.5;
    return s;
}

// The linear colour of image `which` at (u, v): white for -1 (the white texture of a draw without).
glm::dvec3 lookup(int which, double u, double v) {
    const TextureSampler s = linear_repeat();
    std::optional<glm::dvec3> t = glm::dvec3(1.0);
    if (which == 0) t = test::texel_lookup<kBaseW, kBaseH>(u, v, s, [](int x, int y) { return kBase[y][x]; });
    if (which == 1) t = test::texel_lookup<kMapW, kMapH>(u, v, s, [](int x, int y) { return kMap[y][x]; });
    if (which == 2) t = test::texel_lookup<kMap2W, kMap2H>(u, v, s, [](int x, int y) { return kMap2[y][x]; });
    return *t;  // linear filtering: always a value
}

// The expected colour at pixel position (px, py), off the quad nullopt. `as_drawn`: what each map
// multiplies; the negative controls pass another assignment.
std::optional<glm::dvec3> expected_at(const Scene& s, double px, double py, const Maps& as_drawn) {
    const std::optional<SurfacePoint> hit = test::quad_point(s, kSize, px, py);
    if (!hit) return std::nullopt;
    const double u = kU0 + kSu * (hit->position.x + 1.0) / 2.0, v = kV0 + kSv * (1.0 - hit->position.y) / 2.0;
    Material m = s.draws[0].material;
    const glm::dvec3 base = lookup(as_drawn.base, u, v);
    m.diffuse *= base;
    m.ambient *= as_drawn.ambient >= 0 ? lookup(as_drawn.ambient, u, v) : base;
    m.specular *= lookup(as_drawn.specular, u, v);
    m.emission *= lookup(as_drawn.emission, u, v);
    return shade(m, s.lighting, *hit);
}

class TextureMaps : public GpuTest {
protected:
    // The largest error of the frame for `variant` against the expectation with `as_drawn`.
    int max_error(const Scene& s, std::optional<Variant> variant, const Maps& as_drawn, int& compared) {
        const RgbaImage img = render(s, kSize, variant);
        return test::quad_max_error(img, s, kSize, 1, compared,
                                    [&](double px, double py) { return expected_at(s, px, py, as_drawn); });
    }
    // Per fragment and per vertex: within 1 LSB of the expectation on at least 1500 pixels.
    void expect_matches(const Scene& s, const Maps& maps, const char* what) {
        for (const std::optional<Variant> v : {std::optional<Variant>(), std::optional<Variant>(Variant::Gouraud)}) {
            SCOPED_TRACE(std::string(what) + (v ? ", gouraud" : ", per fragment"));
            int compared = 0;
            const int e = max_error(s, v, maps, compared);
            std::printf("[texture-maps] %s %s: %d pixels, max error %d\n", what, v ? "gouraud" : "fragment", compared, e);
            EXPECT_LE(e, 1);
            EXPECT_GE(compared, 1500);
        }
    }
};

Material emissive(const glm::dvec3& e) {
    Material m = Material::colored({0.0, 0.0, 0.0});
    m.emission = e;
    return m;
}

TEST_F(TextureMaps, AnEmissionTextureAloneIsTheTexelTimesTheEmission) {
    // No light and no ambient: each pixel is the sRGB-decoded texel x the emission colour, read at
    // the emission texture's own coordinates (no base colour texture).
    Maps maps;
    maps.emission = 1;
    const Scene s = quad(emissive({0.9, 0.75, 0.6}), maps, false);
    const FeatureChoice c = choose_features(prepare_draws(s), s.lighting, std::nullopt);
    EXPECT_TRUE(c.features.texture);
    EXPECT_TRUE(c.features.emission_map);
    EXPECT_FALSE(c.features.specular_map || c.features.ambient_map);
    expect_matches(s, maps, "emission alone");
    // Negative controls: the same pixels against the emission untextured, and against the base
    // image read as the emission, are far off.
    int compared = 0;
    EXPECT_GT(max_error(s, std::nullopt, Maps{}, compared), 40);
    Maps wrong = maps;
    wrong.emission = 0;
    EXPECT_GT(max_error(s, Variant::Gouraud, wrong, compared), 40);
}

TEST_F(TextureMaps, EmissionIsAddedToTheLitTexturedColour) {
    // The base colour texture on ambient and diffuse, an untextured highlight, and the emission
    // texture: the reference's lit colour plus texel x emission, in both shadings.
    Material m = Material::colored({0.7, 0.6, 0.5});
    m.specular = {0.3, 0.3, 0.3};
    m.shininess = 8.0;
    m.emission = {0.25, 0.2, 0.3};
    Maps maps;
    maps.base = 0;
    maps.emission = 1;
    const Scene s = quad(m, maps, true);
    expect_matches(s, maps, "lit + emission");
    // The viewer's texture toggle leaves every map out: the pixels of the untextured draw.
    Scene plain = s;
    plain.draws[0].base_texture = plain.draws[0].emission_texture = -1;
    const RgbaImage off = render_with(s, kSize, [](Renderer& r) { r.set_textures_shown(false); });
    EXPECT_EQ(off.pixels, render(plain, kSize).pixels);
}

TEST_F(TextureMaps, ASpecularTextureColoursTheHighlight) {
    // Ks x texel: the highlight of a flat quad under an infinite viewer is the same at every
    // point, so the texel alone changes it across the quad.
    Material m = Material::colored({0.3, 0.25, 0.2});
    m.specular = {0.9, 0.8, 0.85};
    m.shininess = 2.0;
    Maps maps;
    maps.base = 0;
    maps.specular = 2;
    const Scene s = quad(m, maps, true);
    const FeatureChoice c = choose_features(prepare_draws(s), s.lighting, std::nullopt);
    EXPECT_TRUE(c.features.specular_map);
    EXPECT_FALSE(c.features.emission_map);
    expect_matches(s, maps, "specular");
    Maps untextured = maps;
    untextured.specular = -1;
    int compared = 0;
    EXPECT_GT(max_error(s, Variant::Gouraud, untextured, compared), 20);
}

TEST_F(TextureMaps, AnAmbientTextureOfItsOwnAndEveryMapAtOnce) {
    Material m = Material::colored({0.6, 0.7, 0.5});
    m.ambient = {0.9, 0.8, 1.0};
    m.specular = {0.5, 0.45, 0.4};
    m.shininess = 3.0;
    m.emission = {0.1, 0.15, 0.05};
    Maps own;
    own.base = 0;
    own.ambient = 2;
    Scene s = quad(m, own, true);
    s.lighting.ambient = {0.6, 0.6, 0.6};  // an ambient term large enough to see
    expect_matches(s, own, "own ambient");
    Maps follows = own;
    follows.ambient = -1;  // the expectation of an ambient colour that follows the base texture
    int compared = 0;
    EXPECT_GT(max_error(s, std::nullopt, follows, compared), 20);
    // An ambient texture on a draw without a base colour texture: the renderer, not the draw's
    // flag, keeps the white base texel off the ambient colour.
    Maps alone;
    alone.ambient = 1;
    Scene lone = quad(m, alone, true);
    lone.lighting.ambient = {0.6, 0.6, 0.6};
    lone.draws[0].texture_tints_ambient = true;  // what a draw that names no base texture carries
    expect_matches(lone, alone, "ambient alone");
    Maps all = own;
    all.emission = 1;
    all.specular = 1;
    Scene every = quad(m, all, true);
    every.lighting.ambient = {0.6, 0.6, 0.6};
    const FeatureChoice c = choose_features(prepare_draws(every), every.lighting, std::nullopt);
    EXPECT_EQ(texture_sets(c.features).size(), 4u);
    expect_matches(every, all, "every map");
}

TEST_F(TextureMaps, WideningToEveryTermDrawsTheSamePixels) {
    // The widest pipeline (white textures for the maps a draw lacks) against the chosen one.
    Maps maps;
    maps.base = 0;
    maps.emission = 1;
    Material m = Material::colored({0.7, 0.6, 0.5});
    m.emission = {0.25, 0.2, 0.3};
    const Scene s = quad(m, maps, true);
    const RgbaImage chosen = render(s, kSize);
    ShaderFeatures widest;
    const RgbaImage wide = render_with(
        s, kSize,
        [&](Renderer& r) {
            r.set_all_terms(true);
            r.set_scene(s);
        },
        [&](const Renderer& r) { widest = r.features().features; });
    EXPECT_TRUE(widest.emission_map && widest.specular_map && widest.ambient_map);
    int worst = 0;
    for (std::size_t i = 0; i < chosen.pixels.size(); ++i) worst = std::max(worst, std::abs(int(chosen.pixels[i]) - int(wide.pixels[i])));
    EXPECT_LE(worst, 1);
}

}  // namespace
}  // namespace lambert
