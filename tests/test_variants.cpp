// Every variant renders the same pixels as the full variant wherever both are exact.
#include <glm/gtc/matrix_transform.hpp>

#include "math/model_stack.hpp"
#include "render/gpu_mesh.hpp"
#include "scene/procedural.hpp"
#include "support/gpu_fixture.hpp"

namespace lambert {
namespace {

using test::GpuTest;

constexpr Extent kSize{128, 96};

int max_channel_difference(const RgbaImage& a, const RgbaImage& b) {
    int worst = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) worst = std::max(worst, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
    return worst;
}

// Rotated, translated, uniformly scaled and mirrored objects: similarities only.
Scene similarity_scene(bool lit) {
    Scene s;
    s.meshes.push_back(make_sphere(48, 24));
    s.meshes.push_back(make_cube());
    ModelStack st;
    st.push();
    st.translate({-1.2, 0.2, 0.0});
    st.rotate(0.7, {1.0, 1.0, 0.0});
    st.scale(glm::dvec3(0.8));
    s.draws.push_back({1, st.top(), Material::colored({0.8, 0.3, 0.2}), false});
    st.pop();
    st.push();
    st.translate({1.0, -0.1, 0.3});
    st.scale({-0.9, 0.9, 0.9});  // mirrored, still a similarity
    s.draws.push_back({0, st.top(), Material::colored({0.2, 0.5, 0.9}), false});
    st.pop();
    if (lit) s.lighting.lights.push_back(Light::directional({-0.3, 0.8, 0.5}, {0.9, 0.9, 0.9}));
    s.lighting.ambient = glm::dvec3(0.15);
    s.camera.eye = {0.0, 0.5, 5.0};
    return s;
}

TEST_F(GpuTest, RigidVariantMatchesFullOnSimilarities) {
    const Scene s = similarity_scene(true);
    Variant chosen{};
    const RgbaImage rigid = render(s, kSize, std::nullopt, &chosen);
    EXPECT_EQ(chosen, Variant::Rigid);
    const RgbaImage full = render(s, kSize, Variant::Full);
    EXPECT_LE(max_channel_difference(rigid, full), 1);
}

TEST_F(GpuTest, AmbientVariantMatchesRigidAndFullWithoutLights) {
    const Scene s = similarity_scene(false);
    Variant chosen{};
    const RgbaImage ambient = render(s, kSize, std::nullopt, &chosen);
    EXPECT_EQ(chosen, Variant::Ambient);
    EXPECT_LE(max_channel_difference(ambient, render(s, kSize, Variant::Rigid)), 1);
    EXPECT_LE(max_channel_difference(ambient, render(s, kSize, Variant::Full)), 1);
}

TEST_F(GpuTest, AmbientVariantUploadsNoNormals) {
    const std::vector<Mesh> cube{make_cube()};
    const GpuMeshes without(context(), cube, false);
    EXPECT_EQ(without.normals(), VK_NULL_HANDLE);
    const GpuMeshes with(context(), cube, true);
    EXPECT_NE(with.normals(), VK_NULL_HANDLE);
}

}  // namespace
}  // namespace lambert
