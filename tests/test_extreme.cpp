// Extreme cases on the GPU: huge translations (camera-relative rendering), huge and tiny overall
// scales, mirrored and flattened transforms, and vertex normals that are zero, NaN or infinite.
// Every pixel of every image is scanned; a NaN reaching the UNORM attachment would store 0.
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "math/model_stack.hpp"
#include "math/raycast.hpp"
#include "math/reference.hpp"
#include "math/reference_camera.hpp"
#include "scene/procedural.hpp"
#include "support/gpu_fixture.hpp"

namespace lambert {
namespace {

using test::GpuTest;

constexpr Extent kSize{160, 120};

// A lit, rotated, non-uniformly scaled sphere and a cube, seen from 10 units; everything is
// moved by `offset` and scaled by `scale` about the origin (camera included), which must not
// change the picture.
Scene placed_scene(glm::dvec3 offset, double scale) {
    Scene s;
    s.meshes.push_back(make_sphere(64, 32));
    s.meshes.push_back(make_cube());
    ModelStack st;
    st.translate(offset);
    st.scale(glm::dvec3(scale));
    st.push();
    st.rotate(0.4, {0.2, 1.0, 0.1});
    st.scale({1.5, 0.8, 1.0});
    s.draws.push_back({0, st.top(), Material::colored({0.8, 0.5, 0.3}), false});
    st.pop();
    st.translate({2.2, -0.5, -1.0});
    st.rotate(0.7, {1.0, 0.3, 0.0});
    st.scale(glm::dvec3(0.6));
    s.draws.push_back({1, st.top(), Material::colored({0.3, 0.6, 0.8}), false});
    s.lighting.ambient = glm::dvec3(0.2);
    s.lighting.lights.push_back(Light::directional({0.5, 0.7, 0.5}, {0.8, 0.8, 0.8}));
    s.camera.eye = offset + scale * glm::dvec3(1.0, 1.5, 10.0);
    s.camera.target = offset + scale * glm::dvec3(0.5, 0.0, 0.0);
    s.camera.fov_y_degrees = 30.0;
    s.camera.z_near = scale * 5.0;
    s.camera.z_far = scale * 20.0;
    s.background = {0.0, 0.0, 0.0};
    return s;
}

struct Diff {
    int max_interior = 0;   // colour difference where both images are covered with margin
    int coverage_off = 0;   // pixels covered in one image only, more than 1 px from any edge
};

bool covered(const RgbaImage& img, int x, int y) {
    const uint8_t* p = img.pixel(uint32_t(x), uint32_t(y));
    return p[0] || p[1] || p[2];
}

Diff compare(const RgbaImage& a, const RgbaImage& b) {
    Diff d;
    for (int y = 1; y < int(kSize.height) - 1; ++y)
        for (int x = 1; x < int(kSize.width) - 1; ++x) {
            bool all_a = true, all_b = true, any_a = false, any_b = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const bool ca = covered(a, x + dx, y + dy), cb = covered(b, x + dx, y + dy);
                    all_a = all_a && ca;
                    all_b = all_b && cb;
                    any_a = any_a || ca;
                    any_b = any_b || cb;
                }
            if (all_a && all_b) {
                for (int c = 0; c < 3; ++c)
                    d.max_interior = std::max(d.max_interior, std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c])));
            }
            // Within 1 pixel: a pixel covered in one image must have coverage in the other's
            // 3x3 neighbourhood.
            if ((covered(a, x, y) && !any_b) || (covered(b, x, y) && !any_a)) ++d.coverage_off;
        }
    return d;
}

TEST_F(GpuTest, HugeTranslationsRenderLikeTheOrigin) {
    const RgbaImage origin = render(placed_scene({0, 0, 0}, 1.0), kSize);
    for (const double t : {1e6, 1e7, 1e8}) {
        const RgbaImage far = render(placed_scene({t, -0.5 * t, 0.25 * t}, 1.0), kSize);
        const Diff d = compare(origin, far);
        EXPECT_LE(d.max_interior, 1) << "at " << t;
        EXPECT_EQ(d.coverage_off, 0) << "at " << t;
    }
}

TEST_F(GpuTest, HugeAndTinyScalesRenderLikeUnitScale) {
    const RgbaImage unit = render(placed_scene({0, 0, 0}, 1.0), kSize);
    for (const double s : {1e-20, 1e-10, 1e10, 1e20}) {
        const Diff d = compare(unit, render(placed_scene({0, 0, 0}, s), kSize));
        EXPECT_LE(d.max_interior, 1) << "scale " << s;
        EXPECT_EQ(d.coverage_off, 0) << "scale " << s;
    }
}

TEST_F(GpuTest, MirroredSceneIsTheMirrorImage) {
    // Mirroring the whole scene in x (objects and camera) mirrors the picture: front faces
    // flipped, normals outward, same shading once the light is mirrored too.
    Scene plain = placed_scene({0, 0, 0}, 1.0);
    Scene mirror = plain;
    const glm::dmat4 m = glm::scale(glm::dmat4(1.0), glm::dvec3(-1.0, 1.0, 1.0));
    for (Draw& d : mirror.draws) d.model = m * d.model;
    mirror.camera.eye.x = -mirror.camera.eye.x;
    mirror.camera.target.x = -mirror.camera.target.x;
    mirror.lighting.lights[0].direction.x = -mirror.lighting.lights[0].direction.x;
    const RgbaImage a = render(plain, kSize), b = render(mirror, kSize);
    RgbaImage flipped = b;  // b mirrored back, column by column
    for (uint32_t y = 0; y < kSize.height; ++y)
        for (uint32_t x = 0; x < kSize.width; ++x)
            std::copy_n(b.pixel(kSize.width - 1 - x, y), 4, flipped.pixels.data() + 4 * (y * kSize.width + x));
    // Rasterization tie-breaking rules are not mirror-symmetric on silhouettes: compare the
    // interiors exactly (±1) and the coverage within a pixel.
    const Diff d = compare(a, flipped);
    EXPECT_LE(d.max_interior, 1);
    EXPECT_EQ(d.coverage_off, 0);
}

// Beside the sphere with bad normals, a sphere with valid ones under a light from the side:
// half of it faces away from the light, so a missing diffuse clamp (max(n.L, 0)) darkens it
// below ambient, and its pixels are held against the ray-cast reference. (With four of five
// normals invalid the bad sphere alone is mostly ambient and cannot show that.)
TEST_F(GpuTest, ZeroNaNAndInfiniteNormalsNeverGiveNaNPixels) {
    Scene s;
    Mesh m = make_sphere(32, 16);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < m.normals.size(); ++i) {
        switch (i % 5) {
            case 0: m.normals[i] = glm::vec3(0.0f); break;
            case 1: m.normals[i] = glm::vec3(nan, 0.0f, 1.0f); break;
            case 2: m.normals[i] = glm::vec3(inf, 0.0f, 0.0f); break;
            case 3: m.normals[i] *= 1e-12f; break;  // tiny but valid: |n|^2 = 1e-24, above safe_normalize's 1e-30
            default: break;
        }
    }
    s.meshes.push_back(m);
    s.meshes.push_back(make_sphere(256, 128));
    glm::dmat4 bad = glm::translate(glm::dmat4(1.0), glm::dvec3(-1.2, 0.0, 0.0));
    bad = glm::scale(bad, glm::dvec3(0.8, 0.5, 1.0));
    const glm::dmat4 good = glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(1.2, 0.0, 0.0)), glm::dvec3(0.9));
    s.draws.push_back({0, bad, Material::colored({0.9, 0.8, 0.7}), true});
    s.draws.push_back({1, good, Material::colored({0.9, 0.8, 0.7}), false});
    s.lighting.ambient = glm::dvec3(0.25);
    s.lighting.lights.push_back(Light::directional({1.0, 0.3, 0.25}, {0.7, 0.7, 0.7}));
    s.camera.eye = {0.0, 0.0, 5.0};
    s.background = {0.0, 0.0, 1.0};  // blue: a covered pixel always has red > 0
    for (Variant v : {Variant::Full, Variant::Rigid}) {
        const RgbaImage img = render(s, kSize, v);
        int covered_px = 0, below_ambient = 0, compared = 0, max_error = 0, unlit_side = 0;
        const int floor = to_unorm8(0.7 * 0.25);  // the darkest channel's ambient term
        for (uint32_t y = 0; y < kSize.height; ++y)
            for (uint32_t x = 0; x < kSize.width; ++x) {
                const uint8_t* p = img.pixel(x, y);
                if (p[2] == 255 && p[0] == 0) continue;  // background
                ++covered_px;
                if (p[0] + 1 < to_unorm8(0.9 * 0.25) || p[2] + 1 < floor) ++below_ambient;
            }
        // The valid sphere: pixels whose 5x5 neighbourhood hits it, against the reference (the
        // 256 x 128 tessellation is within a tenth of a step, as in test_ellipsoid).
        for (int y = 2; y < int(kSize.height) - 2; ++y)
            for (int x = 2; x < int(kSize.width) - 2; ++x) {
                bool inside = true;
                for (int dy = -2; dy <= 2 && inside; ++dy)
                    for (int dx = -2; dx <= 2 && inside; ++dx)
                        inside = intersect_ellipsoid(reference_ray(s.camera, kSize, x + dx + 0.5, y + dy + 0.5), good).has_value();
                if (!inside) continue;
                const auto hit = intersect_ellipsoid(reference_ray(s.camera, kSize, x + 0.5, y + 0.5), good);
                const glm::dvec3 ref = shade(s.draws[1].material.diffuse, s.lighting.ambient, s.lighting.lights, hit->normal);
                unlit_side += glm::dot(hit->normal, glm::normalize(s.lighting.lights[0].direction)) < 0.0;
                const uint8_t* p = img.pixel(uint32_t(x), uint32_t(y));
                for (int ch = 0; ch < 3; ++ch) max_error = std::max(max_error, std::abs(int(p[ch]) - int(to_unorm8(ref[ch]))));
                ++compared;
            }
        EXPECT_GT(covered_px, 2000) << info(v).name;
        EXPECT_EQ(below_ambient, 0) << info(v).name << ": a NaN or negative light reached the image";
        EXPECT_GT(compared, 1000) << info(v).name;
        EXPECT_GT(unlit_side, 200) << info(v).name << ": the valid sphere must have a side facing away from the light";
        EXPECT_LE(max_error, 1) << info(v).name << ": the valid sphere against the reference";
    }
}

TEST_F(GpuTest, FlattenedObjectIsLitAsItsPlane) {
    // A sphere scaled to 0 in y is a disc; the cofactor normal matrix gives it the plane's
    // normal (world y), so it is lit exactly like a flat quad facing up.
    Scene s;
    s.meshes.push_back(make_sphere(64, 32));
    s.draws.push_back({0, glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, 0.0, 1.0)), Material::colored({0.8, 0.8, 0.8}), true});
    s.lighting.ambient = glm::dvec3(0.1);
    s.lighting.lights.push_back(Light::directional({0.0, 1.0, 0.0}, {0.6, 0.6, 0.6}));
    s.camera.eye = {0.0, 4.0, 0.5};
    s.background = {0.0, 0.0, 0.0};
    const RgbaImage img = render(s, kSize);
    const uint8_t* centre = img.pixel(kSize.width / 2, kSize.height / 2);
    EXPECT_NEAR(centre[0], to_unorm8(0.8 * (0.1 + 0.6)), 1);
}

}  // namespace
}  // namespace lambert
