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
//
// Below one step: the same frame read back from a float colour target (no quantization) shows
// what the 8-bit frame can only call "within 1". The estimate above is for a ray meeting the
// surface head-on; a ray at incidence theta meets the facet, which lies inside the surface by
// the sagitta, tan(theta) sagittas to the side, so the normal error grows to about
// (1 + tan theta) delta^2 / 8 * 2.7 * 0.81 (the light's diffuse product): 5e-4 at cos theta =
// 0.43, 0.14 of a step. Required: RMS <= 1e-4 and max <= 0.25 of a step (9.8e-4). A float
// target that quantized to 8 bits would be off by up to 2.0e-3 (RMS ~1.1e-3) and fail both.
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "math/model_stack.hpp"
#include "math/raycast.hpp"
#include "math/reference.hpp"
#include "math/reference_camera.hpp"
#include "render/offscreen_target.hpp"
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
    double linear_max = 0.0;  // float frames: in linear units
    double linear_rms = 0.0;
};

// The pixel's value as an 8-bit frame stores it, or -1 for a float frame (then `linear` is read).
struct Frame {
    const RgbaImage* eight = nullptr;
    const RgbaImageF* linear = nullptr;
};

// Interior: the pixel and its 5x5 neighbourhood all hit the true ellipsoid (so the rendered
// silhouette, off by tessellation, is excluded).
Errors compare_with_raycast(const Frame& frame, const Scene& s) {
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
            for (int ch = 0; ch < 3; ++ch) {
                if (frame.linear) {
                    const double err = std::abs(double(frame.linear->pixel(x, y)[ch]) - std::clamp(v[ch], 0.0, 1.0));
                    e.linear_max = std::max(e.linear_max, std::isnan(err) ? 1.0 : err);
                    sum2 += err * err;
                } else {
                    const int err = std::abs(int(frame.eight->pixel(x, y)[ch]) - int(to_unorm8(v[ch])));
                    e.max_error = std::max(e.max_error, err);
                    sum2 += double(err) * err;
                }
            }
            ++e.interior;
        }
    (frame.linear ? e.linear_rms : e.rms) = e.interior ? std::sqrt(sum2 / (3.0 * e.interior)) : 0.0;
    return e;
}

TEST_F(GpuTest, EllipsoidMatchesTheRaycastReference) {
    const Scene s = ellipsoid_scene();
    Variant chosen{};
    const RgbaImage img = render(s, kSize, std::nullopt, &chosen);
    EXPECT_EQ(chosen, Variant::Full);
    const Errors e = compare_with_raycast({&img, nullptr}, s);
    std::printf("[ellipsoid] full variant: %d interior pixels, max error %d, rms %.3f (8-bit units)\n", e.interior,
                e.max_error, e.rms);
    EXPECT_GT(e.interior, 2000);
    EXPECT_LE(e.max_error, 1);
}

TEST_F(GpuTest, NormalsByTheModelMatrixMeasurablyFail) {
    // The same check must catch the classic mistake: normals transformed by mat3(model).
    const Scene s = ellipsoid_scene();
    const RgbaImage img = render(s, kSize, Variant::Rigid);
    const Errors e = compare_with_raycast({&img, nullptr}, s);
    std::printf("[ellipsoid] mat3(model) variant: max error %d, rms %.3f\n", e.max_error, e.rms);
    EXPECT_GT(e.max_error, 20);
}

TEST_F(GpuTest, EllipsoidFromAFloatTargetIsWellWithinAStep) {
    const Scene s = ellipsoid_scene();
    HeadlessFrames frames(context(), kSize, VK_SAMPLE_COUNT_1_BIT, ColorPrecision::Float32);
    Renderer renderer(context(), frames.target().format());
    renderer.set_scene(s);
    const RgbaImageF img = RgbaImageF::copy_of(frames.render_float(renderer, s.camera));
    const Errors e = compare_with_raycast({nullptr, &img}, s);
    std::printf("[ellipsoid] float target: %d interior pixels, max error %.2e, rms %.2e (linear units)\n", e.interior,
                e.linear_max, e.linear_rms);
    EXPECT_GT(e.interior, 2000);
    EXPECT_LE(e.linear_rms, 1e-4);
    EXPECT_LE(e.linear_max, 0.25 / 255.0);
}

}  // namespace
}  // namespace lambert
