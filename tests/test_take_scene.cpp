// Renderer::take_scene (a one-shot render's upload, render/renderer.hpp): the scene gives up each
// mesh stream as the device buffers take it, so that the mesh data is held once, not twice. Against
// set_scene on a copy of the same scene: the same pixels byte for byte, the same closed-mesh
// analysis; the scene's streams empty with their storage freed (capacity 0), names and draws kept;
// and the meshes read back from the device (uploaded_meshes, for the empty-frame warning) hold
// the same triangles, each with its corners in the same order, so the warning's counts are the
// same. Both ways of writing the streams are covered: several small meshes (one thread) and one
// mesh of more than 131,072 triangles (two threads, render/mesh_layout.hpp).
#include <algorithm>
#include <array>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "render/empty_frame.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "scene/procedural.hpp"
#include "support/gpu_fixture.hpp"

namespace lambert {
namespace {

constexpr Extent kExtent{96, 64};

Scene base_scene() {
    Scene s;
    s.name = "taken";
    s.lighting.ambient = glm::dvec3(0.15);
    s.lighting.lights.push_back(Light::directional(glm::dvec3(-0.5, 0.6, 0.6), glm::dvec3(0.85)));
    s.camera.eye = {0.4, 0.9, 6.0};
    s.camera.target = {0.0, 0.0, 0.0};
    s.camera.z_near = 0.1;
    s.camera.z_far = 100.0;
    return s;
}

glm::dmat4 at(glm::dvec3 p) { return glm::translate(glm::dmat4(1.0), p); }

// Several meshes, one instanced twice, one double-sided (analysed), one with vertex colours.
Scene small_meshes() {
    Scene s = base_scene();
    Mesh colored = make_torus(1.0, 0.35, 24, 12);
    for (std::size_t i = 0; i < colored.positions.size(); ++i)
        colored.colors.push_back(glm::vec3(float(i % 7) / 6.0f, 0.5f, float(i % 3) / 2.0f));
    s.meshes = {make_sphere(32, 16), make_cube(), std::move(colored)};
    s.draws.push_back(Draw{0, at({-1.8, 0.0, 0.0}), Material::colored({0.9, 0.6, 0.3}), true});
    s.draws.push_back(Draw{1, at({1.8, 0.0, 0.0}), Material::colored({0.3, 0.6, 0.9}), false});
    s.draws.push_back(Draw{1, at({0.0, 1.6, -1.0}), Material::colored({0.5, 0.9, 0.4}), false});
    s.draws.push_back(Draw{2, at({0.0, -1.4, 0.0}), Material::colored({1.0, 1.0, 1.0}), false});
    return s;
}

// One sphere of 2 * 384 * 199 = 152,832 triangles: the two-thread path.
Scene one_big_mesh() {
    Scene s = base_scene();
    s.meshes = {make_sphere(384, 200)};
    s.draws.push_back(Draw{0, glm::dmat4(1.0), Material::colored({0.9, 0.6, 0.3}), true});
    return s;
}

// Every triangle as its three corner positions in index order, sorted (the upload reorders
// triangles and vertices).
std::vector<std::array<float, 9>> corner_triples(const Mesh& m) {
    std::vector<std::array<float, 9>> t;
    for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3) {
        std::array<float, 9> c{};
        for (int k = 0; k < 3; ++k)
            for (int a = 0; a < 3; ++a) c[std::size_t(3 * k + a)] = m.positions.at(m.indices[i + std::size_t(k)])[a];
        t.push_back(c);
    }
    std::sort(t.begin(), t.end());
    return t;
}

class TakeSceneTest : public test::GpuTest {
protected:
    void check(const Scene& original) {
        Renderer kept_renderer(context(), OffscreenTarget::kFormat);
        kept_renderer.set_scene(original);
        HeadlessFrames kept_frames(context(), kExtent);
        const RgbaImage kept = RgbaImage::copy_of(kept_frames.render(kept_renderer, original.camera));

        Scene taken = original;
        Renderer renderer(context(), OffscreenTarget::kFormat);
        renderer.take_scene(taken);
        ASSERT_EQ(taken.meshes.size(), original.meshes.size());
        for (std::size_t i = 0; i < taken.meshes.size(); ++i) {
            const Mesh& m = taken.meshes[i];
            EXPECT_EQ(m.name, original.meshes[i].name);
            EXPECT_EQ(m.positions.capacity() + m.normals.capacity() + m.colors.capacity() + m.uvs.capacity() +
                          m.indices.capacity(),
                      0u)
                << "mesh " << i << " still holds its streams after take_scene";
        }
        EXPECT_EQ(taken.draws.size(), original.draws.size());
        EXPECT_EQ(renderer.closed_meshes(), kept_renderer.closed_meshes());
        EXPECT_GT(renderer.closed_meshes(), 0u);  // the double-sided sphere was analysed before it was taken

        HeadlessFrames frames(context(), kExtent);
        const RgbaImage image = RgbaImage::copy_of(frames.render(renderer, taken.camera));
        EXPECT_EQ(image.pixels, kept.pixels) << "take_scene drew other pixels than set_scene";
        EXPECT_GT(std::count(image.pixels.begin(), image.pixels.end(), uint8_t{0}), 0);

        // The device's copy: the same triangles with the same corners, so the same causes.
        Scene uploaded;
        uploaded.draws = original.draws;
        uploaded.meshes = renderer.uploaded_meshes();
        ASSERT_EQ(uploaded.meshes.size(), original.meshes.size());
        for (std::size_t i = 0; i < original.meshes.size(); ++i)
            EXPECT_TRUE(corner_triples(uploaded.meshes[i]) == corner_triples(original.meshes[i])) << "mesh " << i;
        Camera away = original.camera;
        away.target = away.eye + (away.eye - original.camera.target);  // looks away: every triangle outside
        for (const Camera& c : {original.camera, away}) {
            const EmptyFrameCauses a = empty_frame_causes(original, c, kExtent), b = empty_frame_causes(uploaded, c, kExtent);
            EXPECT_EQ(a.triangles, b.triangles);
            EXPECT_EQ(a.outside_view, b.outside_view);
            EXPECT_EQ(a.no_area, b.no_area);
            EXPECT_EQ(a.facing_away, b.facing_away);
            EXPECT_EQ(a.too_small, b.too_small);
        }
    }
};

TEST_F(TakeSceneTest, SeveralSmallMeshes) { check(small_meshes()); }

TEST_F(TakeSceneTest, OneMeshOnTwoThreads) { check(one_big_mesh()); }

}  // namespace
}  // namespace lambert
