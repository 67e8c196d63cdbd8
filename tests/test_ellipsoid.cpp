// A rotated, non-uniformly scaled sphere against an independent double-precision reference:
// the ellipsoid is ray-cast analytically (no tessellation), its normal is normalize(M^-T n),
// and the lecture's formula is evaluated in double.
//
// Tolerance. The mesh is a 256 x 128 UV sphere, so neighbouring vertices are at most
// delta = 2 pi / 256 = 0.025 rad apart. Interpolating unit normals and renormalizing, and the
// facet lying inside the true surface (sagitta ~ delta^2 / 8), shift the shaded normal by
// O(delta^2) ~ 1e-4 rad, times at most the scale ratio 2.7 of this ellipsoid: under 0.1 of an
// 8-bit step. Float arithmetic adds ~1e-6. So each pixel may differ only by the rounding step:
// at most 1. The same check with normals by mat3(model) fails by tens of steps.
#include <cmath>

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

Scene ellipsoid_scene() {
    Scene s;
    s.name = "ellipsoid";
    s.meshes.push_back(make_sphere(256, 128));
    ModelStack stack;
    stack.rotate(0.5, {0.3, 1.0, 0.2});
    stack.scale({1.6, 0.6, 1.0});
    stack.rotate(-0.7, {1.0, 0.0, 0.4});
    s.draws.push_back({0, stack.top(), Material::colored({0.9, 0.7, 0.5}), false});
    s.lighting.ambient = {0.1, 0.1, 0.1};
    s.lighting.lights.push_back(Light::directional(glm::dvec3(0.6, 0.7, 0.4), {0.9, 0.9, 0.9}));
    s.camera.eye = {0.0, 0.4, 4.5};
    s.camera.target = {0.0, 0.0, 0.0};
    s.background = {0.0, 0.0, 0.0};
    return s;
}

struct Errors {
    int interior = 0;
    int max_error = 0;
    double rms = 0.0;
};

// Interior: the pixel and its 5x5 neighbourhood all hit the true ellipsoid (so the rendered
// silhouette, off by tessellation, is excluded).
Errors compare_with_raycast(const RgbaImage& img, const Scene& s) {
    const Draw& d = s.draws.at(0);
    std::vector<std::optional<RayHit>> hits(std::size_t(kSize.width) * kSize.height);
    for (uint32_t y = 0; y < kSize.height; ++y)
        for (uint32_t x = 0; x < kSize.width; ++x)
            hits[y * kSize.width + x] = intersect_ellipsoid(reference_ray(s.camera, kSize, x + 0.5, y + 0.5), d.model);
    Errors e;
    double sum2 = 0;
    for (int y = 2; y < int(kSize.height) - 2; ++y)
        for (int x = 2; x < int(kSize.width) - 2; ++x) {
            bool inside = true;
            for (int dy = -2; dy <= 2 && inside; ++dy)
                for (int dx = -2; dx <= 2; ++dx) inside = inside && hits[(y + dy) * kSize.width + (x + dx)].has_value();
            if (!inside) continue;
            const glm::dvec3 v = shade(d.material.diffuse, s.lighting.ambient, s.lighting.lights, hits[y * kSize.width + x]->normal);
            const uint8_t* p = img.pixel(x, y);
            for (int ch = 0; ch < 3; ++ch) {
                const int err = std::abs(int(p[ch]) - int(to_unorm8(v[ch])));
                e.max_error = std::max(e.max_error, err);
                sum2 += double(err) * err;
            }
            ++e.interior;
        }
    e.rms = e.interior ? std::sqrt(sum2 / (3.0 * e.interior)) : 0.0;
    return e;
}

TEST_F(GpuTest, EllipsoidMatchesTheRaycastReference) {
    const Scene s = ellipsoid_scene();
    Variant chosen{};
    const RgbaImage img = render(s, kSize, std::nullopt, &chosen);
    EXPECT_EQ(chosen, Variant::Full);
    const Errors e = compare_with_raycast(img, s);
    std::printf("[ellipsoid] full variant: %d interior pixels, max error %d, rms %.3f (8-bit units)\n", e.interior,
                e.max_error, e.rms);
    EXPECT_GT(e.interior, 2000);
    EXPECT_LE(e.max_error, 1);
}

TEST_F(GpuTest, NormalsByTheModelMatrixMeasurablyFail) {
    // The same check must catch the classic mistake: normals transformed by mat3(model).
    const Scene s = ellipsoid_scene();
    const Errors e = compare_with_raycast(render(s, kSize, Variant::Rigid), s);
    std::printf("[ellipsoid] mat3(model) variant: max error %d, rms %.3f\n", e.max_error, e.rms);
    EXPECT_GT(e.max_error, 20);
}

}  // namespace
}  // namespace lambert
