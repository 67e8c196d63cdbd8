// Base colour textures on the GPU against the analytic texel lookup. A quad faces the camera with
// texture coordinates that are an affine function of its position (u = u0 + su * (x + 1) / 2,
// v = v0 + sv * (1 - y) / 2), so the coordinate at a pixel centre follows from the reference
// camera ray's hit on the quad. The expected colour is computed here from the texel codes alone:
// sRGB decoding by its formula (IEC 61966-2-1), nearest and bilinear lookup with the Vulkan
// specification's texel coordinates (u * W - 0.5 for linear) and its wrap functions (repeat,
// clamp to edge, mirrored repeat), then the material and the light as the double reference
// shades them. The texture is magnified (about 5 pixels a texel): level 0 and the magnification
// filter decide, as the specification says. ±1 LSB on every pixel whose 3x3 neighbourhood lies on
// the quad; with nearest filtering, pixels within 0.05 texel of a texel edge are left out (the
// rasterizer's coordinate may fall on either side).
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "math/model_stack.hpp"
#include "math/raycast.hpp"
#include "math/reference.hpp"
#include "math/reference_camera.hpp"
#include "render/shader_features.hpp"
#include "scene/draw_list.hpp"
#include "scene/procedural.hpp"
#include "scene/scene_source.hpp"
#include "support/gpu_fixture.hpp"
#include "support/quad_point.hpp"
#include "support/texel_lookup.hpp"

namespace lambert {
namespace {

using test::GpuTest;

constexpr Extent kSize{64, 64};
constexpr uint32_t kW = 4, kH = 3;  // texels
// sRGB codes, chosen far from their linear values (128 decodes to 0.216) and with low codes on
// sRGB's linear segment (10 -> 0.0030).
const uint8_t kTexels[kH][kW][3] = {
    {{255, 10, 128}, {40, 200, 90}, {128, 128, 128}, {230, 60, 20}},
    {{0, 90, 255}, {180, 250, 5}, {70, 30, 160}, {255, 255, 255}},
    {{100, 0, 60}, {20, 140, 220}, {210, 170, 40}, {60, 60, 250}},
};
constexpr double kU0 = -0.8, kSu = 2.6, kV0 = -0.45, kSv = 2.3;  // beyond [0, 1] both ways

RgbaImage texture_image() {
    RgbaImage img{kW, kH, {}};
    for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x) img.pixels.insert(img.pixels.end(), {kTexels[y][x][0], kTexels[y][x][1], kTexels[y][x][2], 255});
    return img;
}

Scene textured_quad(const TextureSampler& sampler, const Material& material, bool lit) {
    Scene s;
    s.name = "textured quad";
    Mesh quad = make_quad();
    for (const glm::vec3& p : quad.positions)
        quad.uvs.emplace_back(float(kU0 + kSu * (p.x + 1.0) / 2.0), float(kV0 + kSv * (1.0 - p.y) / 2.0));
    s.meshes.push_back(quad);
    s.images.push_back({"test texture", std::make_shared<const RgbaImage>(texture_image())});
    Texture t;
    t.sampler = sampler;
    s.textures.push_back(t);
    Draw d{0, glm::dmat4(1.0), material, false};
    d.base_texture = 0;
    s.draws.push_back(d);
    s.lighting.lights.clear();
    s.lighting.ambient = {1.0, 1.0, 1.0};
    if (lit) {
        s.lighting.ambient = {0.2, 0.2, 0.2};
        s.lighting.lights.push_back(Light::directional({0.3, 0.4, 1.0}, {0.9, 0.85, 0.8}));
    }
    s.camera.eye = {0.0, 0.0, 3.0};
    s.camera.z_near = 0.5;
    return s;
}

// The filtered linear colour at (u, v) (support/texel_lookup.hpp), or nullopt for a nearest
// lookup too close to a texel edge.
std::optional<glm::dvec3> lookup(double u, double v, const TextureSampler& s) {
    return test::texel_lookup<kW, kH>(u, v, s, [](int x, int y) { return kTexels[y][x]; });
}

// The expected colour at pixel position (px, py); nullopt off the quad or near a nearest edge.
std::optional<glm::dvec3> expected_at(const Scene& s, double px, double py) {
    const std::optional<SurfacePoint> hit = test::quad_point(s, kSize, px, py);
    if (!hit) return std::nullopt;
    const SurfacePoint& p = *hit;
    const double u = kU0 + kSu * (p.position.x + 1.0) / 2.0, v = kV0 + kSv * (1.0 - p.position.y) / 2.0;
    const std::optional<glm::dvec3> t = lookup(u, v, s.textures[0].sampler);
    if (!t) return std::nullopt;
    Material m = s.draws[0].material;
    m.ambient *= *t;
    m.diffuse *= *t;
    return shade(m, s.lighting, p);
}

class Textures : public GpuTest {
protected:
    int max_error(const RgbaImage& img, const Scene& s, int& compared) {
        return test::quad_max_error(img, s, kSize, 1, compared, [&](double px, double py) { return expected_at(s, px, py); });
    }
};

TextureSampler sampler(TextureFilter f, TextureWrap w, bool mipmaps = false) {
    TextureSampler s;
    s.mag = s.min = f;
    s.mipmaps = mipmaps;
    s.wrap_u = s.wrap_v = w;
    return s;
}

TEST_F(Textures, NearestAndLinearWithEveryWrapModeMatchTheTexelLookup) {
    for (const TextureFilter f : {TextureFilter::Nearest, TextureFilter::Linear})
        for (const TextureWrap w : {TextureWrap::Repeat, TextureWrap::ClampToEdge, TextureWrap::MirroredRepeat}) {
            const Scene s = textured_quad(sampler(f, w), Material::colored({1.0, 0.8, 0.6}), false);
            const char* fname = f == TextureFilter::Nearest ? "nearest" : "linear";
            const char* wname = w == TextureWrap::Repeat ? "repeat" : w == TextureWrap::ClampToEdge ? "clamp" : "mirror";
            SCOPED_TRACE(std::string(fname) + " " + wname);
            int compared = 0;
            const int e = max_error(render(s, kSize), s, compared);
            std::printf("[textures] %s %s: %d pixels, max error %d\n", fname, wname, compared, e);
            EXPECT_GE(compared, 1200);
            EXPECT_LE(e, 1);
        }
}

TEST_F(Textures, MixedWrapModesAndTheDefaultTrilinearSampler) {
    TextureSampler mixed = sampler(TextureFilter::Linear, TextureWrap::Repeat);
    mixed.wrap_v = TextureWrap::MirroredRepeat;
    for (const TextureSampler& smp : {mixed, TextureSampler{}}) {
        SCOPED_TRACE(smp.mipmaps ? "default trilinear" : "mixed");
        const Scene s = textured_quad(smp, Material::colored({0.9, 0.9, 0.9}), false);
        int compared = 0;
        EXPECT_LE(max_error(render(s, kSize), s, compared), 1);
        EXPECT_GE(compared, 1500);
    }
}

TEST_F(Textures, LitPerFragmentAndPerVertexTintAmbientAndDiffuse) {
    Material m = Material::colored({0.9, 0.8, 0.7});
    m.ambient = {0.5, 0.9, 0.6};
    m.specular = {0.3, 0.3, 0.3};  // not textured: added after the texture in both shadings
    m.shininess = 4.0;
    m.emission = {0.05, 0.02, 0.0};
    for (const std::optional<Variant> v : {std::optional<Variant>(), std::optional<Variant>(Variant::Gouraud)}) {
        SCOPED_TRACE(v ? "gouraud" : "per fragment");
        Scene s = textured_quad(sampler(TextureFilter::Linear, TextureWrap::Repeat), m, true);
        s.lighting.viewer = ViewerModel::Infinite;  // a flat quad then shades the same at every vertex
        EXPECT_TRUE(choose_features(prepare_draws(s), s.lighting, v).features.texture);
        int compared = 0;
        EXPECT_LE(max_error(render(s, kSize, v), s, compared), 1);
        EXPECT_GE(compared, 1500);
    }
}

TEST_F(Textures, WithoutTheTextureTheSameQuadIsItsMaterialColour) {
    // Negative control of the lookup: drawn without its texture, the expectation above fails.
    Scene s = textured_quad(sampler(TextureFilter::Linear, TextureWrap::Repeat), Material::colored({1.0, 0.8, 0.6}), false);
    Scene plain = s;
    plain.draws[0].base_texture = -1;
    int compared = 0;
    EXPECT_GT(max_error(render(plain, kSize), s, compared), 40);
    // The viewer's toggle draws the white texture: the material colour, exactly as without one.
    const RgbaImage off = render_with(s, kSize, [](Renderer& r) { r.set_textures_shown(false); });
    EXPECT_EQ(off.pixels, render(plain, kSize).pixels);
}

// BoxTextured (assets/models/box-textured): the Cesium logo on each face, a blue sky over a green
// hill in a circle on grey. Seen from the front, the face shows both regions, the sky above the
// hill (the file's coordinates put the image upright on that face); without its texture the box
// is the factor's white, lit grey, with neither.
TEST_F(Textures, BoxTexturedShowsTheLogosSkyAboveItsHill) {
    SceneFileOptions o;
    o.aspect = 1.0;
    o.camera.view = NamedView::Front;
    const Scene s = load_scene(std::string(LAMBERT_SOURCE_DIR) + "/assets/models/box-textured/BoxTextured.gltf", o);
    const Extent size{128, 128};
    for (const bool textured : {true, false}) {
        Scene drawn = s;
        if (!textured) drawn.draws[0].base_texture = -1;
        const RgbaImage img = render(drawn, size);
        int sky = 0, hill = 0;
        double sky_y = 0, hill_y = 0;
        for (uint32_t y = 0; y < size.height; ++y)
            for (uint32_t x = 0; x < size.width; ++x) {
                const int r = img.pixel(x, y)[0], g = img.pixel(x, y)[1], b = img.pixel(x, y)[2];
                if (b > r + 40 && b > g + 10) ++sky, sky_y += y;
                if (g > 20 && 2 * g > 3 * r && 2 * g > 3 * b) ++hill, hill_y += y;
            }
        std::printf("[box-textured] %s: %d sky pixels (mean row %.1f), %d hill pixels (mean row %.1f)\n",
                    textured ? "textured" : "untextured", sky, sky ? sky_y / sky : 0.0, hill, hill ? hill_y / hill : 0.0);
        if (!textured) {
            EXPECT_EQ(sky + hill, 0);
            continue;
        }
        EXPECT_GE(sky, 300);
        EXPECT_GE(hill, 300);
        EXPECT_LT(sky_y / sky, hill_y / hill);
    }
}

// Duck (assets/models/duck), the glTF sample whose colour is all texture: a yellow duck with an
// orange beak in the Khronos reference screenshot. Seen from the fitted front (glTF's +Z, where
// f3d looks too), the beak points right. In linear output the texture's yellow (sRGB 255, 216, 0)
// is (1, 0.69, 0) times the light, its orange (255, 126, 0) is (1, 0.21, 0): the ratio G/R tells
// them apart whatever the shading. Without its texture the duck is the factor's white, lit grey.
TEST_F(Textures, DuckIsYellowWithAnOrangeBeakPointingRight) {
    SceneFileOptions o;
    o.aspect = 1.5;
    const Scene s = load_scene(std::string(LAMBERT_SOURCE_DIR) + "/assets/models/duck/Duck.glb", o);
    const Extent size{144, 96};
    for (const bool textured : {true, false}) {
        Scene drawn = s;
        if (!textured)
            for (Draw& d : drawn.draws) d.base_texture = -1;
        const RgbaImage img = render(drawn, size);
        int body = 0, beak = 0;
        double body_x = 0, body_y = 0, beak_x = 0, beak_y = 0;
        for (uint32_t y = 0; y < size.height; ++y)
            for (uint32_t x = 0; x < size.width; ++x) {
                const double r = img.pixel(x, y)[0], g = img.pixel(x, y)[1], b = img.pixel(x, y)[2];
                if (r < 40 || b > 0.1 * r) continue;  // background, dark or not a warm colour
                if (g > 0.5 * r && g < 0.85 * r) ++body, body_x += x, body_y += y;
                if (g < 0.35 * r) ++beak, beak_x += x, beak_y += y;
            }
        std::printf("[duck] %s: %d body pixels (mean %.1f, %.1f), %d beak pixels (mean %.1f, %.1f)\n",
                    textured ? "textured" : "untextured", body, body ? body_x / body : 0.0, body ? body_y / body : 0.0, beak,
                    beak ? beak_x / beak : 0.0, beak ? beak_y / beak : 0.0);
        if (!textured) {
            EXPECT_EQ(body + beak, 0);
            continue;
        }
        EXPECT_GE(body, 2000);
        EXPECT_GE(beak, 40);
        EXPECT_LT(beak, body / 10);
        EXPECT_GT(beak_x / beak, body_x / body + 0.15 * size.width);  // in front, to the right
        EXPECT_LT(beak_y / beak, body_y / body);                      // at the head's height
    }
}

}  // namespace
}  // namespace lambert
