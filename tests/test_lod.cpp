// Level of detail (--lod-error, scene/mesh_lod.hpp): the pixels-per-unit bound against the
// projection itself, the simplified sphere's silhouette against an analytic ray cast of the true
// sphere (within PX + 1 pixels), counts that drop, faceted meshes faceted again, and through the
// CLI: no option (or 0) is exact, bad values are usage errors.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

#include "image/png_io.hpp"
#include "math/camera.hpp"
#include "math/raycast.hpp"
#include "math/reference_camera.hpp"
#include "scene/mesh_lod.hpp"
#include "scene/mesh_tools.hpp"
#include "scene/procedural.hpp"
#include "scene/scene_source.hpp"
#include "support/cli.hpp"
#include "support/gpu_fixture.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;

// The image position of a world point in pixels, and whether it is visible (in front of the
// near plane, inside the image), from the projection that the renderer uses.
struct Projected {
    glm::dvec2 px;
    bool visible;
};
Projected project(const Camera& cam, Extent e, glm::dvec3 p) {
    const glm::dvec4 clip = projection(cam, e.aspect()) * view_rotation(cam) * glm::dvec4(p - cam.eye, 1.0);
    const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    const glm::dvec2 px = (ndc + 1.0) * 0.5 * glm::dvec2(e.width, e.height);
    const double depth = glm::dot(p - cam.eye, glm::normalize(cam.target - cam.eye));
    return {px, depth >= cam.z_near && std::abs(ndc.x) <= 1.0 && std::abs(ndc.y) <= 1.0};
}

std::array<glm::dvec3, 8> corners_of(const glm::dmat4& model) {  // of the box [-1, 1]^3
    std::array<glm::dvec3, 8> c;
    for (int i = 0; i < 8; ++i)
        c[i] = glm::dvec3(model * glm::dvec4(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1, 1.0));
    return c;
}

// The largest measured (image displacement / world displacement) over random visible points of
// the box and random directions, for small displacements.
double largest_measured_ratio(const Camera& cam, Extent e, const glm::dmat4& model, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double worst = 0.0;
    for (int i = 0; i < 20000; ++i) {
        // Points on the box's surface and corners weigh most: push one coordinate to a face.
        glm::dvec3 local(u(rng), u(rng), u(rng));
        local[i % 3] = local[i % 3] < 0 ? -1.0 : 1.0;
        if (i % 7 == 0) local = glm::sign(local);
        const glm::dvec3 p = glm::dvec3(model * glm::dvec4(local, 1.0));
        const Projected a = project(cam, e, p);
        if (!a.visible) continue;
        const glm::dvec3 dir = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
        const double eps = 1e-7 * glm::length(p - cam.eye);
        worst = std::max(worst, glm::length(project(cam, e, p + eps * dir).px - a.px) / eps);
    }
    return worst;
}

TEST(LodBound, OneCameraBoundsEveryVisibleDisplacementAndIsTight) {
    std::mt19937 rng(7);
    Camera cam;
    cam.eye = {0.4, 0.3, 4.0};
    cam.target = {0.0, 0.0, 0.0};
    cam.fov_y_degrees = 50.0;
    cam.z_near = 0.5;
    const Extent e{200, 100};
    // A box reaching the image corners near the camera (the largest ratio), one far away, and
    // one the near plane cuts.
    const glm::dmat4 models[] = {
        glm::scale(glm::dmat4(1.0), {2.0, 1.0, 1.5}),
        glm::translate(glm::dmat4(1.0), {0.0, 0.0, -30.0}) * glm::scale(glm::dmat4(1.0), {0.5, 0.5, 0.5}),
        glm::translate(glm::dmat4(1.0), {0.4, 0.3, 3.0}) * glm::rotate(glm::dmat4(1.0), 0.6, {1.0, 1.0, 0.0}),
    };
    for (const glm::dmat4& m : models) {
        const double bound = pixels_per_world_unit(LodView{cam, e, false}, corners_of(m));
        const double measured = largest_measured_ratio(cam, e, m, rng);
        EXPECT_LE(measured, bound * (1.0 + 1e-4));
        EXPECT_GE(measured, 0.4 * bound) << "conservative, but not by more than 2.5x here";
    }
}

TEST(LodBound, TurntableBoundsEveryAngle) {
    std::mt19937 rng(11);
    Camera cam;
    cam.eye = {0.0, 1.0, 5.0};
    cam.target = {0.0, 0.0, 0.0};
    cam.z_near = 0.2;
    const Extent e{160, 120};
    const glm::dmat4 m = glm::translate(glm::dmat4(1.0), {1.5, 0.0, 0.0}) * glm::scale(glm::dmat4(1.0), {0.7, 0.7, 0.7});
    const double bound = pixels_per_world_unit(LodView{cam, e, true}, corners_of(m));
    double measured = 0.0;
    for (int a = 0; a < 48; ++a)
        measured = std::max(measured, largest_measured_ratio(turntable(cam, a * 2.0 * M_PI / 48.0), e, m, rng));
    EXPECT_LE(measured, bound * (1.0 + 1e-4));
    EXPECT_GT(measured, 0.2 * bound);
    // The one-camera bound of the first frame alone is smaller: the box comes nearer as it turns.
    EXPECT_LT(pixels_per_world_unit(LodView{cam, e, false}, corners_of(m)), bound);
}

TEST(LodBound, StretchBoundsTheLinearPart) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const glm::dmat4 rigid = glm::rotate(glm::dmat4(1.0), 0.7, {0.2, 1.0, 0.3}) * glm::scale(glm::dmat4(1.0), glm::dvec3(2.5));
    EXPECT_NEAR(largest_stretch(rigid), 2.5, 1e-9);  // exact for rotation x uniform scale
    const glm::dmat4 skewed = glm::rotate(glm::dmat4(1.0), 0.4, {1.0, 0.0, 0.3}) * glm::scale(glm::dmat4(1.0), {3.0, 0.2, -1.0});
    double worst = 0.0;
    for (int i = 0; i < 10000; ++i) {
        const glm::dvec3 v = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
        worst = std::max(worst, glm::length(glm::dmat3(skewed) * v));
    }
    EXPECT_LE(worst, largest_stretch(skewed) * (1.0 + 1e-12));
    EXPECT_GE(worst, 0.99 * 3.0);
}

// ---- simplification ----

Scene sphere_scene(uint32_t segments, uint32_t rings) {
    Scene s;
    s.meshes.push_back(make_sphere(segments, rings));
    s.draws.push_back(Draw{0, glm::dmat4(1.0), Material::colored({0.9, 0.6, 0.3}), false});
    s.lighting.ambient = glm::dvec3(0.15);
    s.lighting.lights.push_back(Light::directional(glm::dvec3(-0.5, 0.6, 0.6), glm::dvec3(0.85)));
    s.camera.eye = {0.0, 0.4, 2.6};
    s.camera.target = {0.0, 0.0, 0.0};
    s.camera.fov_y_degrees = 60.0;
    s.camera.z_near = 0.5;
    s.camera.z_far = 100.0;
    return s;
}

constexpr Extent kSize{192, 192};

TEST(LodSimplify, CountsDropWithTheBoundAndVerticesStay) {
    Scene coarse = sphere_scene(256, 128), fine = coarse;
    const Mesh original = coarse.meshes[0];
    const auto a = simplify_for_lod(fine, 0.5, LodView{fine.camera, kSize, false});
    const auto b = simplify_for_lod(coarse, 4.0, LodView{coarse.camera, kSize, false});
    ASSERT_EQ(a.size(), 1u);
    EXPECT_EQ(a[0].triangles_before, original.indices.size() / 3);
    EXPECT_LT(a[0].triangles_after, a[0].triangles_before / 2);
    EXPECT_LT(b[0].triangles_after, a[0].triangles_after / 2) << "a larger bound keeps fewer triangles";
    EXPECT_EQ(b[0].triangles_after, coarse.meshes[0].indices.size() / 3);
    EXPECT_GT(b[0].allowed_error, a[0].allowed_error);
    EXPECT_LE(b[0].estimated_error, b[0].allowed_error * 1.001);
    // The vertex buffer is untouched: every kept index names an original vertex with its normal.
    EXPECT_EQ(coarse.meshes[0].positions, original.positions);
    EXPECT_EQ(coarse.meshes[0].normals, original.normals);
    for (const uint32_t i : coarse.meshes[0].indices) EXPECT_LT(i, original.positions.size());
}

TEST(LodSimplify, TheModelScaleCountsInTheObjectSpaceError) {
    // The same image: the unit sphere, and the sphere scaled by 3 seen from 3 times as far (with
    // the near plane too). In object space both may deviate as much: the scale cancels the distance.
    Scene unit = sphere_scene(64, 32), big = unit;
    big.draws[0].model = glm::scale(glm::dmat4(1.0), glm::dvec3(3.0));
    big.camera.eye *= 3.0;
    big.camera.z_near *= 3.0;
    const double a = simplify_for_lod(unit, 2.0, LodView{unit.camera, kSize, false})[0].allowed_error;
    const double b = simplify_for_lod(big, 2.0, LodView{big.camera, kSize, false})[0].allowed_error;
    EXPECT_NEAR(b, a, 1e-9 * a);
    // Drawn twice, near and far, the mesh is simplified for the near draw.
    Scene twice = sphere_scene(64, 32);
    twice.draws.push_back(twice.draws[0]);
    twice.draws[1].model = glm::translate(glm::dmat4(1.0), {0.0, 0.0, -20.0});
    EXPECT_DOUBLE_EQ(simplify_for_lod(twice, 2.0, LodView{twice.camera, kSize, false})[0].allowed_error, a);
}

TEST(LodSimplify, AMeshSmallerThanTheBoundIsKeptWhole) {
    // Far away and with a large bound the simplifier would remove every triangle; the renderer
    // draws no empty mesh, so such a mesh stays as it was.
    for (Mesh mesh : {make_cube(), make_sphere(8, 4), make_cylinder(6)}) {
        Scene s = sphere_scene(8, 4);
        s.meshes[0] = mesh;
        s.draws[0].model = glm::translate(glm::dmat4(1.0), {0.0, 0.0, -500.0});
        const auto r = simplify_for_lod(s, 1000.0, LodView{s.camera, kSize, false});
        EXPECT_EQ(s.meshes[0].indices, mesh.indices) << mesh.name;
        EXPECT_EQ(r[0].triangles_after, r[0].triangles_before) << mesh.name;
    }
}

TEST(LodSimplify, NoDrawNoChangeAndBadValuesRefused) {
    Scene s = sphere_scene(64, 32);
    s.meshes.push_back(make_sphere(64, 32));  // drawn by nobody
    const std::vector<uint32_t> unused = s.meshes[1].indices;
    const auto r = simplify_for_lod(s, 2.0, LodView{s.camera, kSize, false});
    EXPECT_FALSE(r[1].drawn);
    EXPECT_EQ(s.meshes[1].indices, unused);
    EXPECT_THROW(simplify_for_lod(s, 0.0, LodView{s.camera, kSize, false}), std::invalid_argument);
    EXPECT_THROW(simplify_for_lod(s, NAN, LodView{s.camera, kSize, false}), std::invalid_argument);
}

TEST(LodSimplify, FacetedMeshIsSimplifiedAndFacetedAgain) {
    Scene s = sphere_scene(128, 64);
    make_flat(s.meshes[0]);
    const std::size_t before = s.meshes[0].indices.size() / 3;
    const auto r = simplify_for_lod(s, 2.0, LodView{s.camera, kSize, false});
    const Mesh& m = s.meshes[0];
    EXPECT_LT(r[0].triangles_after, before / 2);
    ASSERT_EQ(m.indices.size(), 3 * r[0].triangles_after);
    ASSERT_EQ(m.positions.size(), m.indices.size());
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::dvec3 a = m.positions[t], b = m.positions[t + 1], c = m.positions[t + 2];
        const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
        for (int k = 0; k < 3; ++k) ASSERT_LT(glm::length(glm::dvec3(m.normals[t + k]) - n), 1e-5) << "triangle " << t / 3;
        ASSERT_GT(glm::dot(n, a), 0.0) << "outward winding kept";
    }
}

// ---- on the GPU: the silhouette against the true sphere ----

class LodGpuTest : public test::GpuTest {
protected:
    // Pixels whose coverage differs from the ray cast of the true unit sphere by more than
    // `tolerance` pixels: covered (or not) where every pixel centre within `tolerance` agrees
    // that the true sphere is not (or is) there.
    int off_by_more_than(const Scene& s, double tolerance) {
        const RgbaImage img = render(s, kSize);
        const auto hit = [&](int x, int y) {
            return intersect_ellipsoid(reference_ray(s.camera, kSize, x + 0.5, y + 0.5), glm::dmat4(1.0)).has_value();
        };
        const int w = int(kSize.width), h = int(kSize.height), r = int(std::ceil(tolerance));
        std::vector<char> truth(std::size_t(w) * h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) truth[std::size_t(y) * w + x] = hit(x, y);
        int bad = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const uint8_t* p = img.pixel(uint32_t(x), uint32_t(y));
                const bool covered = (p[0] | p[1] | p[2]) != 0;
                const bool here = truth[std::size_t(y) * w + x];
                if (covered == here) continue;
                bool boundary_near = false;
                for (int dy = -r; dy <= r && !boundary_near; ++dy)
                    for (int dx = -r; dx <= r && !boundary_near; ++dx) {
                        const int qx = x + dx, qy = y + dy;
                        if (qx < 0 || qy < 0 || qx >= w || qy >= h || dx * dx + dy * dy > tolerance * tolerance) continue;
                        boundary_near = truth[std::size_t(qy) * w + qx] != here;
                    }
                bad += boundary_near ? 0 : 1;
            }
        return bad;
    }
};

TEST_F(LodGpuTest, SimplifiedSphereStaysWithinTheBoundPlusOnePixel) {
    for (const double px : {1.0, 3.0}) {
        Scene s = sphere_scene(256, 128);
        const auto r = simplify_for_lod(s, px, LodView{s.camera, kSize, false});
        EXPECT_LT(r[0].triangles_after, r[0].triangles_before / 4) << px;
        EXPECT_EQ(off_by_more_than(s, px + 1.0), 0) << "--lod-error " << px << ": " << r[0].triangles_after << " triangles";
    }
}

TEST_F(LodGpuTest, TheSilhouetteCheckSeesACoarseSphere) {
    // The negative control: simplified for 16 px, the sphere leaves the 2-pixel band.
    Scene s = sphere_scene(256, 128);
    simplify_for_lod(s, 16.0, LodView{s.camera, kSize, false});
    EXPECT_GT(off_by_more_than(s, 2.0), 20);
}

// ---- the command line ----

class LodCli : public test::GpuTest {
protected:
    void SetUp() override {
        test::GpuTest::SetUp();
        dir_ = fs::temp_directory_path() / ("lambert-lod-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
        std::ofstream(dir_ / "sphere.json") << R"({
  "lambert": 1,
  "camera": { "fit": false, "eye": [0, 0.4, 2.6], "target": [0, 0, 0], "fov_y": 60, "near": 0.5 },
  "lights": [ { "direction": [-0.5, 0.6, 0.6], "diffuse": [0.85, 0.85, 0.85] } ],
  "nodes": [ { "color": [0.9, 0.6, 0.3], "mesh": { "type": "sphere", "segments": 256, "rings": 128 } } ]
})";
    }
    void TearDown() override {
        fs::remove_all(dir_);
        test::GpuTest::TearDown();
    }
    std::string cli_render(const std::string& extra, const std::string& png) {
        const auto r = test::run_lambert("render " + (dir_ / "sphere.json").string() + " --size 96x96 -o " +
                                         (dir_ / png).string() + " " + extra);
        EXPECT_EQ(r.exit_code, 0) << r.output;
        return r.output;
    }
    fs::path dir_;
};

TEST_F(LodCli, WithoutTheOptionTheFrameIsExact) {
    cli_render("", "plain.png");
    cli_render("--lod-error 0", "zero.png");
    const std::string explained = cli_render("--lod-error 2 --explain", "lod.png");
    // The exact frame: the scene file loaded and drawn as it is, in process.
    SceneFileOptions so;
    so.aspect = 1.0;
    const RgbaImage exact = render(load_scene((dir_ / "sphere.json").string(), so), {96, 96});
    const RgbaImage plain = read_png(dir_ / "plain.png");
    EXPECT_TRUE(plain.pixels == exact.pixels) << "without --lod-error the CLI draws the mesh as loaded";
    EXPECT_TRUE(plain.pixels == read_png(dir_ / "zero.png").pixels);
    EXPECT_FALSE(plain.pixels == read_png(dir_ / "lod.png").pixels) << "the control: 2 px changes this frame";
    EXPECT_NE(explained.find("level of detail (--lod-error 2 px)"), std::string::npos) << explained;
    EXPECT_NE(explained.find("65024 -> "), std::string::npos) << explained;
    EXPECT_EQ(cli_render("--explain", "plain2.png").find("level of detail"), std::string::npos);
}

TEST_F(LodCli, BadValuesAreUsageErrors) {
    for (const auto& [value, message] : std::initializer_list<std::pair<std::string, std::string>>{
             {"-1", "--lod-error: -1 is outside 0 to 10000"},
             {"abc", "'abc' is not a number"},
             {"nan", "'nan' is not a number"},
             {"inf", "'inf' is not a number"},
             {"1e9", "1e9 is outside 0 to 10000"}}) {
        for (const std::string cmd : {"render --frames 2", "render"}) {
            const auto r = test::run_lambert(cmd + " default --size 16x16 -o " + (dir_ / "x.png").string() +
                                             " --lod-error " + value);
            EXPECT_EQ(r.exit_code, 2) << cmd << " " << value << ": " << r.output;
            EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
        }
    }
    EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

}  // namespace
}  // namespace lambert
