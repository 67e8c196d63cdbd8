// Vertex colours (glTF COLOR_0): a colour per vertex multiplies the material's ambient and
// diffuse colours. On the GPU against the double-precision reference: the quad's colours are an
// affine function of the model-space position, so the rasterizer's (perspective-correct,
// barycentric) interpolation reproduces that function exactly at every interior pixel, and the
// reference shades Material{ambient * c(P), diffuse * c(P)} at the ray's hit P: within 1 LSB,
// per fragment and per vertex (a flat quad under a directional light shades linearly in c, so
// Gouraud's interpolation of per-vertex results is the same function). The importer: every
// component type the specification allows, against k / 255 and k / 65535.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "math/model_stack.hpp"
#include "math/raycast.hpp"
#include "math/reference.hpp"
#include "math/reference_camera.hpp"
#include "render/shader_features.hpp"
#include "scene/draw_list.hpp"
#include "scene/input_error.hpp"
#include "scene/procedural.hpp"
#include "support/base64.hpp"
#include "support/gpu_fixture.hpp"
#include "support/import_util.hpp"
#include "support/quad_point.hpp"

namespace lambert {
namespace {

using test::GpuTest;

constexpr Extent kSize{120, 90};

// c(p) = c0 + gx * p.x + gy * p.y over the quad's [-1, 1]^2, within [0.1, 0.9].
const glm::dvec3 kC0{0.5, 0.55, 0.45}, kGx{0.35, -0.2, 0.05}, kGy{-0.1, 0.3, 0.35};
glm::dvec3 affine_colour(const glm::dvec3& p) { return kC0 + kGx * p.x + kGy * p.y; }

Scene coloured_quad(const Material& material, double yaw) {
    Scene s;
    s.name = "coloured quad";
    Mesh quad = make_quad();
    for (const glm::vec3& p : quad.positions) quad.colors.push_back(glm::vec3(affine_colour(glm::dvec3(p))));
    s.meshes.push_back(quad);
    ModelStack stack;
    stack.rotate(yaw, {0.0, 1.0, 0.0});
    stack.scale({1.5, 1.1, 1.0});
    s.draws.push_back({0, stack.top(), material, false});
    s.lighting.ambient = {0.15, 0.15, 0.15};
    s.lighting.lights.push_back(Light::directional({0.4, 0.5, 1.0}, {0.8, 0.75, 0.7}));
    s.camera.eye = {0.3, 0.2, 3.0};
    s.camera.target = {0.0, 0.0, 0.0};
    s.camera.z_near = 0.5;
    s.camera.z_far = 10.0;
    return s;
}

// The reference at pixel position (px, py), or nullopt off the quad.
std::optional<glm::dvec3> reference_at(const Scene& s, double px, double py) {
    const Draw& d = s.draws.at(0);
    const std::optional<SurfacePoint> hit = test::quad_point(s, kSize, px, py);
    if (!hit) return std::nullopt;
    const SurfacePoint& p = *hit;
    const glm::dvec3 local = glm::dvec3(glm::inverse(d.model) * glm::dvec4(p.position, 1.0));
    const glm::dvec3 c = affine_colour(local);
    Material m = d.material;
    m.ambient *= c;
    m.diffuse *= c;
    return shade(m, s.lighting, p);
}

class VertexColors : public GpuTest {
protected:
    // Max error over the pixels whose 5x5 neighbourhood lies on the quad; counts them in `compared`.
    int max_error(const RgbaImage& img, const Scene& s, int& compared) {
        return test::quad_max_error(img, s, kSize, 2, compared, [&](double px, double py) { return reference_at(s, px, py); });
    }
};

TEST_F(VertexColors, TintAmbientAndDiffuseAsTheFormulaSays) {
    Material different = Material::colored({0.9, 0.8, 0.7});
    different.ambient = {0.3, 0.9, 0.6};  // ambient != diffuse: the materials buffer carries both
    for (const Material& m : {Material::colored({0.9, 0.8, 0.7}), different})
        for (const double yaw : {0.0, 0.5})
            for (const std::optional<Variant> v : {std::optional<Variant>(), std::optional<Variant>(Variant::Gouraud)}) {
                const Scene s = coloured_quad(m, yaw);
                const FeatureChoice fc = choose_features(prepare_draws(s), s.lighting, v);
                EXPECT_TRUE(fc.features.vertex_color);
                int compared = 0;
                const int e = max_error(render(s, kSize, v), s, compared);
                SCOPED_TRACE(std::string(v ? "gouraud" : "per fragment") + ", yaw " + std::to_string(yaw) +
                             (m.ambient == m.diffuse ? ", one colour" : ", ambient != diffuse"));
                EXPECT_GE(compared, 3000);
                EXPECT_LE(e, 1);
                std::printf("[vertex-colours] %s yaw %.1f %s: %d pixels, max error %d\n", v ? "gouraud" : "fragment", yaw,
                            m.ambient == m.diffuse ? "one colour" : "two colours", compared, e);
            }
}

TEST_F(VertexColors, AmbientOnlySceneIsTintedToo) {
    Scene s = coloured_quad(Material::colored({0.9, 0.8, 0.7}), 0.2);
    s.lighting.lights.clear();  // the ambient variant: no normals, the colour stream still read
    s.lighting.ambient = {0.9, 0.9, 0.9};
    int compared = 0;
    Variant chosen{};
    const RgbaImage img = render(s, kSize, std::nullopt, &chosen);
    EXPECT_EQ(chosen, Variant::Ambient);
    EXPECT_LE(max_error(img, s, compared), 1);
    EXPECT_GE(compared, 3000);
}

TEST(VertexColorChoice, LeftOutWithoutColoursOrWithoutATermThatReadsThem) {
    Scene s = coloured_quad(Material::colored({0.9, 0.8, 0.7}), 0.0);
    EXPECT_TRUE(choose_features(prepare_draws(s), s.lighting, std::nullopt).features.vertex_color);
    Scene emissive = s;  // only emission, which the colour does not tint
    Material glow;
    glow.ambient = glow.diffuse = glm::dvec3(0.0);
    glow.emission = {0.5, 0.2, 0.1};
    emissive.draws[0].material = glow;
    EXPECT_FALSE(choose_features(prepare_draws(emissive), emissive.lighting, std::nullopt).features.vertex_color);
    s.meshes[0].colors.clear();
    EXPECT_FALSE(choose_features(prepare_draws(s), s.lighting, std::nullopt).features.vertex_color);
}

// ---- import ----

using test::base64;

template <class T>
std::string raw(const std::vector<T>& v) {
    return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

// One triangle with COLOR_0 of `component_type` and `type`, the colour bytes `colour` after the
// 36 position bytes.
std::string coloured_triangle(int component_type, const char* type, bool normalized, const std::string& colour, int count = 3) {
    const std::string positions = raw(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
    const std::string data = positions + colour;
    return std::string(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)") +
           R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"COLOR_0":1}}]}],"accessors":[)" +
           R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},)" + R"({"bufferView":1,"componentType":)" +
           std::to_string(component_type) + R"(,"count":)" + std::to_string(count) + R"(,"type":")" + type + "\"" +
           (normalized ? R"(,"normalized":true)" : "") + "}]," +
           R"("bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":)" +
           std::to_string(colour.size()) + "}]," + R"("buffers":[{"byteLength":)" + std::to_string(data.size()) +
           R"(,"uri":"data:application/octet-stream;base64,)" + base64(data) + "\"}]}";
}

TEST(VertexColorImport, EveryComponentTypeOfTheSpecification) {
    test::TempDir dir;
    struct Case {
        const char* name;
        int component_type;
        const char* type;
        std::string bytes;
        std::vector<glm::dvec3> want;
    };
    const std::vector<Case> cases = {
        {"float vec3", 5126, "VEC3", raw(std::vector<float>{1, 0, 0, 0, 0.5f, 0, 0.25f, 0.25f, 1}),
         {{1, 0, 0}, {0, 0.5, 0}, {0.25, 0.25, 1}}},
        {"unorm8 vec4", 5121, "VEC4", raw(std::vector<uint8_t>{255, 0, 51, 7, 0, 128, 0, 255, 1, 2, 3, 0}),
         {{1, 0, 51 / 255.0}, {0, 128 / 255.0, 0}, {1 / 255.0, 2 / 255.0, 3 / 255.0}}},
        {"unorm16 vec3", 5123, "VEC3", raw(std::vector<uint16_t>{65535, 0, 1000, 0, 32768, 0, 1, 2, 65534}),
         {{1, 0, 1000 / 65535.0}, {0, 32768 / 65535.0, 0}, {1 / 65535.0, 2 / 65535.0, 65534 / 65535.0}}},
        {"float out of range", 5126, "VEC3", raw(std::vector<float>{2, -1, 0.5f, 0, 0, 0, 1, 1, 1}),
         {{1, 0, 0.5}, {0, 0, 0}, {1, 1, 1}}},  // clamped to [0, 1]
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const Scene s = test::load(dir.write("c.gltf", coloured_triangle(c.component_type, c.type, c.component_type != 5126, c.bytes)));
        ASSERT_EQ(s.meshes.size(), 1u);
        const Mesh& m = s.meshes[0];
        ASSERT_EQ(m.colors.size(), m.positions.size());
        // make_flat may have reordered vertices: match each by its position.
        const glm::dvec3 corners[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
        for (std::size_t i = 0; i < m.positions.size(); ++i)
            for (int k = 0; k < 3; ++k) {
                if (glm::dvec3(m.positions[i]) != corners[k]) continue;
                for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(m.colors[i][ch], c.want[std::size_t(k)][ch], 1e-7) << i;
            }
    }
}

TEST(VertexColorImport, BadColourAccessorsAreRefusedNamingThem) {
    test::TempDir dir;
    const std::string bytes3 = raw(std::vector<uint8_t>{255, 0, 0, 0, 255, 0, 0, 0, 255});
    struct Case {
        std::string gltf;
        const char* says;
    };
    const Case cases[] = {
        {coloured_triangle(5121, "VEC3", false, bytes3), "componentType must be FLOAT or normalized"},
        {coloured_triangle(5121, "VEC2", true, raw(std::vector<uint8_t>{1, 2, 3, 4, 5, 6})), "type must be VEC3 or VEC4"},
        {coloured_triangle(5121, "VEC3", true, raw(std::vector<uint8_t>{1, 2, 3, 4, 5, 6}), 2), "COLOR_0 has 2 elements, POSITION 3"},
    };
    for (const Case& c : cases) {
        const std::filesystem::path p = dir.write("bad.gltf", c.gltf);
        try {
            test::load(p);
            ADD_FAILURE() << "accepted: " << c.says;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("COLOR_0"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("bad.gltf"), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace lambert
