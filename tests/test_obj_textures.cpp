// OBJ/MTL texture maps on the GPU against the analytic texel lookup (support/texel_lookup.hpp).
// An OBJ quad faces the camera with `vt` coordinates that are an affine function of its position
// (u = U0 + SU (x + 1) / 2, v = V0 + SV (y + 1) / 2, OBJ's v up), beyond [0, 1] both ways, and a
// map_Kd of tests/data/obj-textures/texels.png, whose 4x3 texels are asymmetric both ways (the
// table below; make_images.py wrote the image from it). The expected colour at a pixel follows
// from the reference camera ray's hit on the quad: the map options' uv' = uv * s + o, the flip to
// the image's rows (1 - v'), the lookup, then Kd x texel (and Ka x texel where the ambient colour
// follows the diffuse one) shaded by the double reference. ±1 LSB on every pixel whose 3x3
// neighbourhood lies on the quad.
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include <glm/geometric.hpp>

#include "math/raycast.hpp"
#include "math/reference.hpp"
#include "math/reference_camera.hpp"
#include "render/shader_features.hpp"
#include "scene/draw_list.hpp"
#include "support/gpu_fixture.hpp"
#include "support/import_util.hpp"
#include "support/quad_point.hpp"
#include "support/texel_lookup.hpp"

namespace lambert {
namespace {

using test::GpuTest;
namespace fs = std::filesystem;

constexpr Extent kSize{64, 64};
constexpr int kW = 4, kH = 3;
const uint8_t kTexels[kH][kW][3] = {
    {{255, 10, 128}, {40, 200, 90}, {128, 128, 128}, {230, 60, 20}},
    {{0, 90, 255}, {180, 250, 5}, {70, 30, 160}, {255, 255, 255}},
    {{100, 0, 60}, {20, 140, 220}, {210, 170, 40}, {60, 60, 250}},
};
const auto kCodes = [](int x, int y) { return kTexels[y][x]; };
constexpr double kU0 = -0.8, kSu = 2.6, kV0 = -0.45, kSv = 2.3;

// A folder with quad.obj, quad.mtl (`mtl` after its newmtl line) and the texel image.
struct ObjQuad {
    test::TempDir dir;
    fs::path obj;
    explicit ObjQuad(const std::string& mtl) {
        dir.write("texels.png", test::read_text(fs::path(LAMBERT_SOURCE_DIR) / "tests/data/obj-textures/texels.png"));
        std::string text = "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 1\n";
        for (const auto& [x, y] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
            text += "vt " + std::to_string(kU0 + kSu * (x + 1) / 2.0) + " " + std::to_string(kV0 + kSv * (y + 1) / 2.0) + "\n";
        text += "usemtl m\nf 1/1/1 2/2/1 3/3/1 4/4/1\n";
        obj = dir.write("quad.obj", text);
        dir.write("quad.mtl", "newmtl m\n" + mtl);
    }
};

Scene load_quad(const fs::path& obj, bool lit) {
    Scene s = test::load(obj);
    s.camera = Camera();
    s.camera.eye = {0.0, 0.0, 3.0};
    s.camera.z_near = 0.5;
    s.lighting = Lighting();
    s.lighting.lights.clear();
    s.lighting.ambient = {1.0, 1.0, 1.0};
    if (lit) {
        s.lighting.ambient = {0.2, 0.2, 0.2};
        s.lighting.lights.push_back(Light::directional({0.3, 0.4, 1.0}, {0.9, 0.85, 0.8}));
        s.lighting.viewer = ViewerModel::Infinite;  // a flat quad then shades the same at every vertex
    }
    return s;
}

// What the test's .mtl says, independent of the importer: the material's colours (as floats, as
// the file's numbers are read), whether the texture multiplies the ambient colour, the options.
struct MapOptions {
    Material material;
    bool tints_ambient = true;
    bool tints_emission = false;  // a map_Ke of the same image: Ke x texel
    double offset[2] = {0.0, 0.0};
    double scale[2] = {1.0, 1.0};
    bool flip = true;  // false: the expectation of a lookup that forgets OBJ's v runs up
};

glm::dvec3 f3(float r, float g, float b) { return {r, g, b}; }

// The expected colour at pixel position (px, py); nullopt off the quad or near a nearest edge.
std::optional<glm::dvec3> expected_at(const Scene& s, double px, double py, const MapOptions& o) {
    const std::optional<SurfacePoint> hit = test::quad_point(s, kSize, px, py);
    if (!hit) return std::nullopt;
    const SurfacePoint& p = *hit;
    const double u = kU0 + kSu * (p.position.x + 1.0) / 2.0, v = kV0 + kSv * (p.position.y + 1.0) / 2.0;
    const double tu = u * o.scale[0] + o.offset[0], tv = v * o.scale[1] + o.offset[1];
    const std::optional<glm::dvec3> t = test::texel_lookup<kW, kH>(tu, o.flip ? 1.0 - tv : tv, s.textures[0].sampler, kCodes);
    if (!t) return std::nullopt;
    Material m = o.material;
    if (o.tints_ambient) m.ambient *= *t;
    m.diffuse *= *t;
    if (o.tints_emission) m.emission *= *t;
    return shade(m, s.lighting, p);
}

class ObjTextures : public GpuTest {
protected:
    int max_error(const RgbaImage& img, const Scene& s, int& compared, const MapOptions& o) {
        return test::quad_max_error(img, s, kSize, 1, compared, [&](double px, double py) { return expected_at(s, px, py, o); });
    }
};

TEST_F(ObjTextures, MapKdTimesKdMatchesTheTexelLookupLinearAndNearest) {
    const ObjQuad q("Kd 0.9 0.8 0.7\nmap_Kd texels.png\n");
    for (const TextureFilter f : {TextureFilter::Linear, TextureFilter::Nearest}) {
        Scene s = load_quad(q.obj, false);
        ASSERT_EQ(s.draws.size(), 1u);
        ASSERT_EQ(s.draws[0].base_texture, 0);
        EXPECT_TRUE(s.warnings.empty());
        // MTL has no filter statement: the default sampler is trilinear (linear when magnified);
        // nearest is set here to check the coordinates texel by texel.
        if (f == TextureFilter::Nearest) s.textures[0].sampler.mag = s.textures[0].sampler.min = f;
        const char* name = f == TextureFilter::Nearest ? "nearest" : "linear";
        SCOPED_TRACE(name);
        MapOptions o;
        o.material.ambient = o.material.diffuse = f3(0.9f, 0.8f, 0.7f);
        int compared = 0;
        const RgbaImage img = render(s, kSize);
        const int e = max_error(img, s, compared, o);
        std::printf("[obj-textures] map_Kd %s: %d pixels, max error %d\n", name, compared, e);
        EXPECT_GE(compared, 1200);
        EXPECT_LE(e, 1);
        // The same pixels against a lookup that keeps OBJ's v as the image's: the asymmetric image
        // tells them apart (the v flip is what makes the first check pass).
        int unflipped = 0;
        o.flip = false;
        EXPECT_GT(max_error(img, s, unflipped, o), 40);
    }
}

TEST_F(ObjTextures, OffsetScaleAndClampOptions) {
    const ObjQuad q("Kd 1 0.9 0.8\nmap_Kd -o 0.25 -0.5 -s 0.75 1.5 -clamp on texels.png\n");
    const Scene s = load_quad(q.obj, false);
    ASSERT_EQ(s.draws.at(0).base_texture, 0);
    EXPECT_EQ(s.textures[0].sampler.wrap_u, TextureWrap::ClampToEdge);
    MapOptions o;
    o.material.ambient = o.material.diffuse = f3(1.0f, 0.9f, 0.8f);
    o.offset[0] = 0.25;
    o.offset[1] = -0.5;
    o.scale[0] = 0.75;
    o.scale[1] = 1.5;
    int compared = 0;
    EXPECT_LE(max_error(render(s, kSize), s, compared, o), 1);
    EXPECT_GE(compared, 1200);
}

TEST_F(ObjTextures, KaOfItsOwnStaysUntexturedAndKaZeroFollowsKd) {
    for (const bool own : {true, false}) {
        const ObjQuad q(  // a fresh folder each turn (the same one, emptied)
std::string(own ? "Ka 0.5 0.9 0.6\n" : "Ka 0 0 0\n") +
                        "Kd 0.9 0.8 0.7\nKs 0.3 0.3 0.3\nNs 4\nillum 2\nKe 0.05 0.02 0\nmap_Kd texels.png\n");
        for (const std::optional<Variant> v : {std::optional<Variant>(), std::optional<Variant>(Variant::Gouraud)}) {
            SCOPED_TRACE(std::string(own ? "own Ka" : "Ka follows Kd") + (v ? ", gouraud" : ", per fragment"));
            const Scene s = load_quad(q.obj, true);
            ASSERT_EQ(s.draws.at(0).base_texture, 0);
            EXPECT_EQ(s.draws[0].texture_tints_ambient, !own);
            const FeatureChoice c = choose_features(prepare_draws(s), s.lighting, v);
            EXPECT_TRUE(c.features.texture);
            EXPECT_TRUE(c.features.material_buffer);
            MapOptions o;
            o.material.diffuse = f3(0.9f, 0.8f, 0.7f);
            o.material.ambient = own ? f3(0.5f, 0.9f, 0.6f) : o.material.diffuse;
            o.material.specular = f3(0.3f, 0.3f, 0.3f);
            o.material.shininess = 4.0;
            o.material.emission = f3(0.05f, 0.02f, 0.0f);
            o.tints_ambient = !own;
            int compared = 0;
            const int e = max_error(render(s, kSize, v), s, compared, o);
            std::printf("[obj-textures] %s %s: max error %d\n", own ? "own Ka" : "Ka follows", v ? "gouraud" : "fragment", e);
            EXPECT_LE(e, 1);
            EXPECT_GE(compared, 1200);
        }
    }
}

TEST_F(ObjTextures, AmbientOnlyWithAnUntexturedKaUsesTheMaterialsBuffer) {
    // Only the ambient term is live: one pushed colour would be tinted; the buffer's flag is not.
    const ObjQuad q("Ka 0.5 0.9 0.6\nKd 0.9 0.8 0.7\nmap_Kd texels.png\n");
    const Scene s = load_quad(q.obj, false);
    const FeatureChoice c = choose_features(prepare_draws(s), s.lighting, std::nullopt);
    EXPECT_TRUE(c.features.material_buffer);
    const RgbaImage img = render(s, kSize);
    const uint8_t* centre = img.pixel(32, 32);
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(int(centre[ch]), int(to_unorm8(std::array{0.5, 0.9, 0.6}[std::size_t(ch)])), 1);
}

TEST_F(ObjTextures, MapKeTimesKeIsTheEmissionAtItsOwnOptions) {
    // No map_Kd, black Kd and Ka, no light: each pixel is Ke x the map_Ke texel, read at map_Ke's
    // -o/-s (the mesh's coordinates), per fragment and per vertex.
    const ObjQuad q("Ka 0 0 0\nKd 0 0 0\nKe 0.9 0.8 0.7\nmap_Ke -o 0.25 -0.5 -s 0.75 1.5 texels.png\n");
    for (const std::optional<Variant> v : {std::optional<Variant>(), std::optional<Variant>(Variant::Gouraud)}) {
        SCOPED_TRACE(v ? "gouraud" : "per fragment");
        Scene s = load_quad(q.obj, false);
        s.lighting.ambient = glm::dvec3(0.0);
        ASSERT_EQ(s.draws.at(0).base_texture, -1);
        ASSERT_EQ(s.draws[0].emission_texture, 0);
        EXPECT_TRUE(s.warnings.empty());
        MapOptions o;
        o.material.ambient = o.material.diffuse = glm::dvec3(0.0);
        o.material.emission = f3(0.9f, 0.8f, 0.7f);
        o.tints_emission = true;
        o.offset[0] = 0.25;
        o.offset[1] = -0.5;
        o.scale[0] = 0.75;
        o.scale[1] = 1.5;
        int compared = 0;
        const RgbaImage img = render(s, kSize, v);
        const int e = max_error(img, s, compared, o);
        std::printf("[obj-textures] map_Ke %s: %d pixels, max error %d\n", v ? "gouraud" : "fragment", compared, e);
        EXPECT_LE(e, 1);
        EXPECT_GE(compared, 1200);
        o.tints_emission = false;  // negative control: the emission untextured
        EXPECT_GT(max_error(img, s, compared, o), 40);
    }
}

TEST_F(ObjTextures, AMissingMapDrawsThePixelsOfNoMap) {
    Scene a, b;  // one scratch folder per test: the second quad replaces the first
    {
        const ObjQuad missing("Kd 0.9 0.8 0.7\nmap_Kd not-there.png\n");
        a = load_quad(missing.obj, true);
    }
    {
        const ObjQuad none("Kd 0.9 0.8 0.7\n");
        b = load_quad(none.obj, true);
    }
    EXPECT_EQ(a.draws.at(0).base_texture, -1);
    EXPECT_EQ(a.warnings.size(), 1u);
    EXPECT_TRUE(a.meshes.at(0).uvs.empty());
    EXPECT_EQ(render(a, kSize).pixels, render(b, kSize).pixels);
}

}  // namespace
}  // namespace lambert
