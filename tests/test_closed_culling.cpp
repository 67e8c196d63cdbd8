// Back-face culling of double-sided closed meshes (scene/mesh_shape.hpp, Renderer::
// set_closed_back_culling). First the shape analysis on meshes whose answer is known by
// construction; then on the GPU: where the optimization applies, only silhouette pixels may
// change (judged by an independent ray cast of the true sphere), and where it must not apply
// (eye inside, near plane cutting, inside-out or open meshes) it is not applied and the
// pixels are exactly those of drawing both sides.
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "math/raycast.hpp"
#include "math/reference_camera.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "scene/mesh_shape.hpp"
#include "scene/procedural.hpp"
#include "support/gpu_fixture.hpp"

namespace lambert {
namespace {

Mesh reversed(Mesh m) {
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) std::swap(m.indices[t + 1], m.indices[t + 2]);
    return m;
}

Mesh merged(Mesh a, const Mesh& b, const glm::dmat4& place_b) {
    const auto base = static_cast<uint32_t>(a.positions.size());
    for (const glm::vec3& p : b.positions) a.positions.push_back(glm::vec3(place_b * glm::dvec4(p, 1.0)));
    a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
    for (uint32_t i : b.indices) a.indices.push_back(base + i);
    return a;
}

TEST(MeshShapeTest, ClosedOutwardMeshes) {
    for (const Mesh& m : {make_sphere(32, 16), make_sphere(3, 2), make_cube(), make_cylinder(20), make_torus(2.0, 0.5, 24, 12)}) {
        const MeshShape s = analyse_shape(m);
        EXPECT_TRUE(s.analysed) << m.name;
        EXPECT_TRUE(s.closed) << m.name;  // the cube's 24 vertices weld to 8, the sphere's seam and poles too
        EXPECT_TRUE(s.outward) << m.name;
        EXPECT_EQ(s.components, 1u) << m.name;
    }
    // Two separate spheres in one mesh (concave as a whole): two outward components.
    const Mesh two = merged(make_sphere(16, 8), make_sphere(16, 8), glm::translate(glm::dmat4(1.0), {3.0, 0.0, 0.0}));
    const MeshShape s = analyse_shape(two);
    EXPECT_TRUE(s.outward);
    EXPECT_EQ(s.components, 2u);
}

TEST(MeshShapeTest, InsideOutOrHollowIsNotOutward) {
    const MeshShape inverted = analyse_shape(reversed(make_sphere(32, 16)));
    EXPECT_TRUE(inverted.closed);
    EXPECT_FALSE(inverted.outward);
    // A hollow ball: the inner shell faces inward, so that component has a negative volume.
    // Correct for a solid, but the per-component test refuses it (conservative).
    const Mesh hollow = merged(make_sphere(32, 16), reversed(make_sphere(32, 16)),
                               glm::scale(glm::dmat4(1.0), glm::dvec3(0.5)));
    const MeshShape h = analyse_shape(hollow);
    EXPECT_TRUE(h.closed);
    EXPECT_FALSE(h.outward);
}

// Two shells that touch at one welded corner: an outward cube and a smaller inside-out one.
// Joined through the shared vertex they would sum to a positive volume; components are joined
// across edges only, so the inside-out one is seen.
TEST(MeshShapeTest, ShellsTouchingAtAVertexAreSeparateComponents) {
    const glm::dmat4 corner = glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(1.5)), glm::dvec3(0.5));
    const MeshShape s = analyse_shape(merged(make_cube(), reversed(make_cube()), corner));
    EXPECT_TRUE(s.closed);
    EXPECT_FALSE(s.outward);
    const MeshShape both_out = analyse_shape(merged(make_cube(), make_cube(), corner));
    EXPECT_TRUE(both_out.outward);
    EXPECT_EQ(both_out.components, 2u);
}

// A double cone whose two apexes each have 100,000 edges: the analysis must stay fast (it once
// scanned a whole row for every edge, quadratic in the valence: minutes at this size).
TEST(MeshShapeTest, HighValenceFanIsAnalysed) {
    constexpr uint32_t kRing = 100000;
    Mesh m;
    for (uint32_t i = 0; i < kRing; ++i) {
        const double phi = 2.0 * std::acos(-1.0) * i / kRing;
        m.positions.emplace_back(float(std::cos(phi)), float(std::sin(phi)), 0.0f);
    }
    m.positions.emplace_back(0.0f, 0.0f, 1.0f);   // top apex
    m.positions.emplace_back(0.0f, 0.0f, -1.0f);  // bottom apex
    m.normals.assign(m.positions.size(), glm::vec3(0, 0, 1));
    for (uint32_t i = 0; i < kRing; ++i) {
        const uint32_t j = (i + 1) % kRing;
        m.indices.insert(m.indices.end(), {i, j, kRing});       // counter-clockwise seen from above
        m.indices.insert(m.indices.end(), {j, i, kRing + 1});   // and from below
    }
    const MeshShape s = analyse_shape(m);
    EXPECT_TRUE(s.closed);
    EXPECT_TRUE(s.outward);
    EXPECT_EQ(s.components, 1u);
}

TEST(MeshShapeTest, OpenDuplicatedOrFlatIsRefused) {
    Mesh open = make_sphere(32, 16);
    open.indices.resize(open.indices.size() - 3);  // one triangle missing: a hole
    EXPECT_FALSE(analyse_shape(open).closed);

    Mesh doubled = make_cube();
    doubled.indices.insert(doubled.indices.end(), doubled.indices.begin(), doubled.indices.begin() + 3);
    EXPECT_FALSE(analyse_shape(doubled).closed);  // an edge used twice in the same direction

    EXPECT_FALSE(analyse_shape(make_quad()).closed);
    // Two triangles back to back: closed and consistently wound, but with no volume.
    Mesh pillow;
    pillow.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    pillow.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    pillow.indices = {0, 1, 2, 0, 2, 1};
    const MeshShape p = analyse_shape(pillow);
    EXPECT_TRUE(p.closed);
    EXPECT_FALSE(p.outward);
}

TEST(MeshShapeTest, WeldsSignedZeroAndIgnoresDegenerateTriangles) {
    // A tetrahedron whose apex appears twice, once as (-0, -0, 1): the same point.
    Mesh t;
    t.positions = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, -1, 0}, {-0.0f, -0.0f, 1}};
    t.normals.assign(t.positions.size(), glm::vec3(0, 0, 1));
    // Outward faces: base BDC (normal -z), ABC, ACD (with the apex's copy), ADB.
    t.indices = {1, 3, 2, 0, 1, 2, 4, 2, 3, 0, 3, 1};
    EXPECT_TRUE(analyse_shape(t).closed);
    EXPECT_TRUE(analyse_shape(t).outward) << "winding of the test mesh";
    t.indices.insert(t.indices.end(), {0, 4, 1});  // welded, it repeats a vertex: covers nothing
    EXPECT_TRUE(analyse_shape(t).outward);
}

TEST(MeshShapeTest, HugeMeshesAreNotAnalysed) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.indices.assign(3 * (kShapeAnalysisMaxTriangles + 1), 0);
    EXPECT_FALSE(analyse_shape(m).analysed);
    EXPECT_FALSE(analyse_shape(m).outward);
}

// ---- GPU ----

constexpr Extent kSize{160, 120};

Scene sphere_scene(Mesh mesh, const glm::dmat4& model, glm::dvec3 eye, glm::dvec3 target, double z_near = 0.1) {
    Scene s;
    s.name = "double-sided";
    s.meshes.push_back(std::move(mesh));
    s.draws.push_back(Draw{0, model, Material::colored({0.9, 0.6, 0.3}), true});
    s.lighting.ambient = glm::dvec3(0.15);
    s.lighting.lights.push_back(Light::directional(glm::dvec3(-0.5, 0.6, 0.6), glm::dvec3(0.85)));
    s.background = {0.0, 0.0, 0.0};
    s.camera.eye = eye;
    s.camera.target = target;
    s.camera.z_near = z_near;
    s.camera.z_far = 100.0;
    return s;
}

class ClosedCullingGpuTest : public test::GpuTest {
protected:
    RgbaImage draw(const Scene& scene, bool closed_culling, uint32_t* back_culled) {
        return render_with(
            scene, kSize, [&](Renderer& r) { r.set_closed_back_culling(closed_culling); },
            [&](const Renderer& r) { *back_culled = r.back_culled_draws(); });
    }
    // Renders with the optimization on and off; expects it applied (or not) as said.
    std::pair<RgbaImage, RgbaImage> on_off(const Scene& s, bool expect_applied) {
        uint32_t on_count = 0, off_count = 0;
        RgbaImage on = draw(s, true, &on_count);
        RgbaImage off = draw(s, false, &off_count);
        EXPECT_EQ(on_count, expect_applied ? 1u : 0u);
        EXPECT_EQ(off_count, 0u);
        return {std::move(on), std::move(off)};
    }
};

int lit_pixels(const RgbaImage& img) {
    int n = 0;
    for (std::size_t i = 0; i < img.pixels.size(); i += 4) n += (img.pixels[i] | img.pixels[i + 1] | img.pixels[i + 2]) != 0;
    return n;
}

// Pixels that differ between the images must have, within 2 pixels, both rays that hit the true
// (ray-cast) ellipsoid and rays that miss it: the silhouette.
void expect_only_silhouette_differs(const RgbaImage& a, const RgbaImage& b, const Scene& s) {
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    const glm::dmat4& model = s.draws.at(0).model;
    int differing = 0, off_silhouette = 0;
    for (uint32_t y = 0; y < kSize.height; ++y)
        for (uint32_t x = 0; x < kSize.width; ++x) {
            if (std::equal(a.pixel(x, y), a.pixel(x, y) + 3, b.pixel(x, y))) continue;
            ++differing;
            bool hit = false, miss = false;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    const bool h = intersect_ellipsoid(reference_ray(s.camera, kSize, x + dx + 0.5, y + dy + 0.5), model).has_value();
                    (h ? hit : miss) = true;
                }
            off_silhouette += (hit && miss) ? 0 : 1;
        }
    EXPECT_EQ(off_silhouette, 0) << differing << " pixels differ";
    EXPECT_LE(differing, 40);  // a few ties along a silhouette of ~300 pixels, if any
}

TEST_F(ClosedCullingGpuTest, OutsideAClosedMeshOnlySilhouetteTiesChange) {
    const glm::dmat4 model = glm::scale(glm::rotate(glm::dmat4(1.0), 0.4, {0.2, 1.0, 0.1}), glm::dvec3(1.3, 0.9, 1.0));
    const Scene s = sphere_scene(make_sphere(64, 32), model, {0.3, 0.5, 4.0}, {0.0, 0.0, 0.0});
    const auto [on, off] = on_off(s, true);
    expect_only_silhouette_differs(on, off, s);
    EXPECT_GT(lit_pixels(on), 3000);
}

TEST_F(ClosedCullingGpuTest, MirroredTransformStillCullsTheBackFaces) {
    const glm::dmat4 model = glm::scale(glm::dmat4(1.0), glm::dvec3(-1.0, 1.0, 1.0));
    const Scene s = sphere_scene(make_sphere(64, 32), model, {0.3, 0.5, 4.0}, {0.0, 0.0, 0.0});
    const auto [on, off] = on_off(s, true);
    expect_only_silhouette_differs(on, off, s);
    EXPECT_GT(lit_pixels(on), 3000);  // the front faces, flipped with the mirror, are kept
}

TEST_F(ClosedCullingGpuTest, EyeInsideOrNearPlaneCuttingKeepsBothSides) {
    const Scene inside = sphere_scene(make_sphere(64, 32), glm::scale(glm::dmat4(1.0), glm::dvec3(5.0)), {0.5, 0.2, 0.3},
                                      {0.0, 0.0, -1.0});
    const auto [a_on, a_off] = on_off(inside, false);
    EXPECT_TRUE(a_on.pixels == a_off.pixels);
    EXPECT_EQ(lit_pixels(a_on), int(kSize.width * kSize.height));  // the inside fills the view

    // The eye outside the sphere, but the near plane slices its front cap off: through the cut
    // the inside (back faces) shows.
    const Scene sliced = sphere_scene(make_sphere(64, 32), glm::dmat4(1.0), {0.0, 0.0, 1.5}, {0.0, 0.0, 0.0}, 0.8);
    const auto [b_on, b_off] = on_off(sliced, false);
    EXPECT_TRUE(b_on.pixels == b_off.pixels);
}

TEST_F(ClosedCullingGpuTest, InsideOutAndOpenMeshesKeepBothSides) {
    const Scene inverted = sphere_scene(reversed(make_sphere(64, 32)), glm::dmat4(1.0), {0.3, 0.5, 4.0}, {0, 0, 0});
    const auto [a_on, a_off] = on_off(inverted, false);
    EXPECT_TRUE(a_on.pixels == a_off.pixels);
    EXPECT_GT(lit_pixels(a_on), 3000);  // culled as if outward, it would have vanished

    Mesh open = make_sphere(64, 32);
    open.indices.resize(open.indices.size() / 2);  // the upper half: a bowl seen from above
    const Scene bowl = sphere_scene(std::move(open), glm::dmat4(1.0), {0.0, 3.0, 2.0}, {0, 0, 0});
    const auto [b_on, b_off] = on_off(bowl, false);
    EXPECT_TRUE(b_on.pixels == b_off.pixels);
}

}  // namespace
}  // namespace lambert
