// Frustum culling (render/frustum.hpp, Renderer::set_frustum_culling): the plane test on its own,
// then on the GPU: scenes with objects fully visible, partly visible, just outside a plane,
// behind the eye, past the far plane and wrapped around the eye must render identical pixels
// with culling on and off, and exactly the objects that cannot be seen must be culled.
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "render/frustum.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "scene/procedural.hpp"
#include "support/clip_space.hpp"
#include "support/gpu_fixture.hpp"

namespace lambert {
namespace {

using test::at;

constexpr Extent kExtent{128, 64};  // aspect 2: right edge at x = 2 tan(22.5 deg) * depth

glm::dmat4 clip_of(const Camera& c, const glm::dmat4& model) { return test::clip_of(c, model, kExtent); }

const double kRightSlope = 2.0 * std::tan(std::acos(-1.0) / 8.0);  // x / depth at the right edge

TEST(FrustumTest, PlaneTestIsConservative) {
    const Camera c = test::forward_camera();
    const MeshBox unit{glm::dvec3(-1.0), glm::dvec3(1.0)};
    EXPECT_FALSE(outside_frustum(unit, clip_of(c, at({0, 0, -10}))));
    // The box's worst corner (x - 1 at depth 11) decides: just past it is outside, just before is not.
    const double edge = kRightSlope * 11.0 + 1.0;
    EXPECT_TRUE(outside_frustum(unit, clip_of(c, at({edge + 0.01, 0, -10}))));
    EXPECT_FALSE(outside_frustum(unit, clip_of(c, at({edge - 0.01, 0, -10}))));
    EXPECT_TRUE(outside_frustum(unit, clip_of(c, at({0, 0, 5}))));        // behind the eye
    EXPECT_TRUE(outside_frustum(unit, clip_of(c, at({0, 0, -60}))));      // past the far plane
    EXPECT_FALSE(outside_frustum(unit, clip_of(c, at({0, 0, 0.5}))));     // around the eye
    EXPECT_FALSE(outside_frustum(unit, clip_of(c, at({0, 0, 2}, 3.0))));  // behind, but wraps around
    EXPECT_FALSE(outside_frustum(MeshBox{}, clip_of(c, at({0, 0, 5}))));  // empty box: drawn
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(outside_frustum(unit, clip_of(c, at({nan, 0, 5}))));     // NaN: drawn
}

// Reverse-Z (math/camera.hpp): with an infinite far plane nothing in front of the eye is past
// it, however far; behind the eye and beside the frustum still are. The near-plane test of
// closed-mesh culling reads the near plane as clip w - z, for finite and infinite far planes.
TEST(FrustumTest, InfiniteFarPlaneAndTheNearPlaneUnderReverseZ) {
    const MeshBox unit{glm::dvec3(-1.0), glm::dvec3(1.0)};
    for (double far : {50.0, std::numeric_limits<double>::infinity()}) {
        SCOPED_TRACE(far);
        Camera c = test::forward_camera();
        c.z_far = far;
        EXPECT_EQ(outside_frustum(unit, clip_of(c, at({0, 0, -60}))), !std::isinf(far));
        EXPECT_EQ(outside_frustum(unit, clip_of(c, at({0, 0, -1e30}, 1e20))), !std::isinf(far));
        EXPECT_TRUE(outside_frustum(unit, clip_of(c, at({0, 0, 5}))));  // behind the eye
        const double edge = kRightSlope * 11.0 + 1.0;
        EXPECT_TRUE(outside_frustum(unit, clip_of(c, at({edge + 0.01, 0, -10}))));
        EXPECT_FALSE(outside_frustum(unit, clip_of(c, at({edge - 0.01, 0, -10}))));

        EXPECT_TRUE(beyond_near_plane(unit, clip_of(c, at({0, 0, -10}))));
        EXPECT_TRUE(beyond_near_plane(unit, clip_of(c, at({0, 0, -1.2}))));    // nearest face at 0.2 > near 0.1
        EXPECT_FALSE(beyond_near_plane(unit, clip_of(c, at({0, 0, -1.05}))));  // the near plane (0.1) cuts it
        EXPECT_FALSE(beyond_near_plane(unit, clip_of(c, at({0, 0, 0}))));      // around the eye
        EXPECT_FALSE(beyond_near_plane(unit, clip_of(c, at({0, 0, 5}))));      // behind the eye
        EXPECT_FALSE(beyond_near_plane(MeshBox{}, clip_of(c, at({0, 0, -10}))));
    }
}

TEST(FrustumTest, MeshBoxCoversEveryPosition) {
    const Mesh m = make_torus(2.0, 0.5, 24, 12);
    const MeshBox b = mesh_box(m.positions);
    for (const glm::vec3& p : m.positions)
        for (int k = 0; k < 3; ++k) {
            EXPECT_LE(b.lo[k], p[k]);
            EXPECT_GE(b.hi[k], p[k]);
        }
    EXPECT_NEAR(b.hi.x, 2.5, 1e-6);
}

class FrustumGpuTest : public test::GpuTest {
protected:
    // Renders `scene` with culling on or off; returns the pixels and the culled-draw count.
    RgbaImage draw(const Scene& scene, bool culling, uint32_t* culled) {
        return render_with(
            scene, kExtent, [&](Renderer& r) { r.set_frustum_culling(culling); },
            [&](const Renderer& r) { *culled = r.culled_draws(); });
    }
};

Scene culling_scene() {
    Scene s;
    s.name = "culling";
    s.camera = test::forward_camera();
    s.lighting.ambient = glm::dvec3(0.2);
    s.lighting.lights.push_back(Light::directional(glm::dvec3(0.3, 0.5, 1.0), glm::dvec3(0.8)));
    s.meshes.push_back(make_sphere(32, 16));
    s.meshes.push_back(make_cube());
    const double edge = kRightSlope * 11.0 + 1.0;
    auto add = [&](uint32_t mesh, const glm::dmat4& m, glm::dvec3 color, bool two_sided = false) {
        s.draws.push_back(Draw{mesh, m, Material::colored(color), two_sided});
    };
    add(0, at({0, 0, -10}), {0.9, 0.2, 0.2});                          // fully visible
    add(0, at({kRightSlope * 10.0, 0, -10}), {0.2, 0.9, 0.2});         // straddles the right edge
    add(1, at({-kRightSlope * 8.0, 4.0, -8}), {0.2, 0.2, 0.9});        // straddles the left and top edges
    add(0, at({0, 0, -0.15}, 0.2), {0.9, 0.9, 0.2}, true);             // straddles the near plane
    add(0, at({0, 0, 2}, 3.0), {0.5, 0.5, 0.5}, true);                 // centre behind, wraps around the eye
    add(0, at({edge + 0.01, 0, -10}), {1.0, 1.0, 1.0});                // just outside the right plane
    add(1, at({0, 0, 5}), {1.0, 1.0, 1.0});                            // behind the eye
    add(0, at({0, 0, -60}), {1.0, 1.0, 1.0});                          // past the far plane
    // A mirrored, non-uniformly scaled cube just below the bottom edge.
    add(1, glm::scale(at({0, -kRightSlope / 2.0 * 20.0 - 3.0, -20}), glm::dvec3(-1.0, 0.5, 2.0)), {1, 1, 1});
    return s;
}

TEST_F(FrustumGpuTest, SamePixelsWithAndWithoutCulling) {
    Scene s = culling_scene();
    s.draws.erase(s.draws.begin() + 4);  // the wrap-around sphere would hide everything else
    uint32_t culled_on = 0, culled_off = 0;
    const RgbaImage on = draw(s, true, &culled_on);
    const RgbaImage off = draw(s, false, &culled_off);
    EXPECT_EQ(culled_off, 0u);
    EXPECT_EQ(culled_on, 4u);  // just outside, behind, past far, below the bottom
    ASSERT_EQ(on.pixels.size(), off.pixels.size());
    EXPECT_TRUE(on.pixels == off.pixels) << "culling changed pixels";
    // The partly visible objects really reach the image: not all background.
    int lit = 0;
    for (std::size_t i = 0; i < on.pixels.size(); i += 4) lit += on.pixels[i] + on.pixels[i + 1] + on.pixels[i + 2] > 0;
    EXPECT_GT(lit, 100);
}

TEST_F(FrustumGpuTest, ObjectAroundTheEyeIsNeverCulled) {
    const Scene s = culling_scene();
    uint32_t culled_on = 0, culled_off = 0;
    const RgbaImage on = draw(s, true, &culled_on);
    const RgbaImage off = draw(s, false, &culled_off);
    EXPECT_EQ(culled_on, 4u);
    EXPECT_TRUE(on.pixels == off.pixels);
}

}  // namespace
}  // namespace lambert
