// The float colour target (ColorPrecision::Float32, render/frame_images.hpp) against the lecture's
// formula in double: flat lit quads, whose every interior pixel has one exact value, read back as
// floats must equal shade() to float precision (not to one 8-bit step), values above 1 must
// survive (per fragment, per vertex and through the MSAA resolve), and the 8-bit target of the
// same scene must still store round(255 * clamp(v)).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <glm/geometric.hpp>

#include "math/model_stack.hpp"
#include "math/raycast.hpp"
#include "math/reference.hpp"
#include "math/reference_camera.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "scene/procedural.hpp"
#include "support/gpu_fixture.hpp"

namespace lambert {
namespace {

using test::GpuTest;

constexpr Extent kSize{96, 72};

// Four quads of different colours, each turned to its own normal, under one directional light
// brighter than 1 and a strong ambient: several channels of the formula exceed 1.
Scene quads_scene() {
    Scene s;
    s.name = "float-quads";
    s.meshes.push_back(make_quad());
    const glm::dvec3 colours[4] = {{0.9, 0.6, 0.3}, {0.2, 0.7, 0.95}, {0.55, 0.55, 0.1}, {0.35, 0.15, 0.8}};
    const double yaw[4] = {0.0, 0.5, -0.4, 0.25};
    const double pitch[4] = {0.0, -0.3, 0.2, 0.45};
    for (int i = 0; i < 4; ++i) {
        ModelStack stack;
        stack.translate({i % 2 == 0 ? -1.1 : 1.1, i < 2 ? 0.8 : -0.8, 0.0});
        stack.rotate(yaw[i], {0.0, 1.0, 0.0});
        stack.rotate(pitch[i], {1.0, 0.0, 0.0});
        stack.scale({0.9, 0.65, 1.0});
        s.draws.push_back({0, stack.top(), Material::colored(colours[i]), false});
    }
    s.lighting.ambient = {0.45, 0.4, 0.5};
    s.lighting.lights.push_back(Light::directional({0.3, 0.4, 1.0}, {1.6, 1.4, 1.2}));
    s.camera.eye = {0.0, 0.0, 4.5};
    s.camera.target = {0.0, 0.0, 0.0};
    s.camera.z_near = 0.5;
    s.background = {0.125, 0.25, 0.0625};  // exact in float
    return s;
}

// The formula at the pixel position (px, py), or nullopt where no quad is hit.
std::optional<glm::dvec3> reference_at(const Scene& s, double px, double py) {
    const Ray ray = reference_ray(s.camera, kSize, px, py);
    std::optional<RayHit> best;
    const Draw* drawn = nullptr;
    for (const Draw& d : s.draws) {
        const auto hit = intersect_quad(ray, d.model);
        if (hit && hit->front && (!best || hit->t < best->t)) {
            best = hit;
            drawn = &d;
        }
    }
    if (!best) return std::nullopt;
    SurfacePoint p;
    p.position = ray.origin + best->t * ray.direction;
    p.normal = best->normal;
    p.to_viewer = glm::normalize(s.camera.eye - p.position);
    return shade(drawn->material, s.lighting, p);
}

struct Interior {
    uint32_t x, y;
    glm::dvec3 value;
};

// Pixels whose 5x5 neighbourhood hits a quad with the same value as the centre (flat quads: the
// value is constant on each), so that no edge or coverage question enters.
std::vector<Interior> interior_pixels(const Scene& s) {
    std::vector<Interior> out;
    for (uint32_t y = 2; y + 2 < kSize.height; ++y)
        for (uint32_t x = 2; x + 2 < kSize.width; ++x) {
            const auto v = reference_at(s, x + 0.5, y + 0.5);
            bool same = v.has_value();
            for (int dy = -2; dy <= 2 && same; ++dy)
                for (int dx = -2; dx <= 2 && same; ++dx) {
                    const auto w = reference_at(s, x + dx + 0.5, y + dy + 0.5);
                    same = w && glm::length(*w - *v) < 1e-9;
                }
            if (same) out.push_back({x, y, *v});
        }
    return out;
}

// Pixels no quad comes within 3 pixels of.
std::vector<glm::uvec2> background_pixels(const Scene& s) {
    std::vector<glm::uvec2> out;
    for (uint32_t y = 0; y < kSize.height; ++y)
        for (uint32_t x = 0; x < kSize.width; ++x) {
            bool empty = true;
            for (int dy = -3; dy <= 3 && empty; ++dy)
                for (int dx = -3; dx <= 3 && empty; ++dx) empty = !reference_at(s, x + dx + 0.5, y + dy + 0.5);
            if (empty) out.push_back({x, y});
        }
    return out;
}

struct FloatComparison {
    double max_relative = 0.0;
    double max_value = 0.0;  // the largest reference channel compared
    int compared = 0;
};

FloatComparison compare(const RgbaImageF& img, const std::vector<Interior>& interior) {
    FloatComparison c;
    for (const Interior& p : interior) {
        const float* px = img.pixel(p.x, p.y);
        for (int ch = 0; ch < 3; ++ch) {
            const double r = p.value[ch];
            c.max_relative = std::max(c.max_relative, std::abs(double(px[ch]) - r) / std::max(std::abs(r), 1e-3));
            c.max_value = std::max(c.max_value, r);
        }
        EXPECT_EQ(px[3], 1.0f) << "alpha at " << p.x << "," << p.y;
        ++c.compared;
    }
    return c;
}

class FloatTarget : public GpuTest {
protected:
    RgbaImageF render_float(const Scene& s, VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT,
                            std::optional<Variant> variant = std::nullopt) {
        HeadlessFrames frames(context(), kSize, samples, ColorPrecision::Float32);
        Renderer renderer(context(), frames.target().format());
        renderer.set_scene(s, variant);
        return RgbaImageF::copy_of(frames.render_float(renderer, s.camera));
    }

    void expect_formula(const RgbaImageF& img, const Scene& s, const char* what) {
        const std::vector<Interior> interior = interior_pixels(s);
        ASSERT_GT(interior.size(), 1500u);
        const FloatComparison c = compare(img, interior);
        std::printf("[float-target] %s: %d pixels, max relative error %.3g, largest value %.4f\n", what, c.compared,
                    c.max_relative, c.max_value);
        EXPECT_LE(c.max_relative, 1e-6) << what;
        EXPECT_GT(c.max_value, 1.5) << "the scene must exceed 1 somewhere";
    }
};

TEST_F(FloatTarget, FlatQuadsEqualTheFormulaToFloatPrecisionAndKeepValuesAboveOne) {
    const Scene s = quads_scene();
    const RgbaImageF img = render_float(s);
    ASSERT_EQ(img.width, kSize.width);
    expect_formula(img, s, "1x, per fragment");
    // The largest channel read back really is above 1 (not clamped, not wrapped).
    float largest = 0.0f;
    for (std::size_t i = 0; i < img.pixels.size(); i += 4) largest = std::max(largest, img.pixels[i]);
    EXPECT_GT(largest, 1.5f);
    // Background: the clear colour exactly, opaque.
    const std::vector<glm::uvec2> empty = background_pixels(s);
    ASSERT_GT(empty.size(), 200u);
    for (const glm::uvec2 p : empty) {
        const float* px = img.pixel(p.x, p.y);
        ASSERT_EQ(px[0], 0.125f);
        ASSERT_EQ(px[1], 0.25f);
        ASSERT_EQ(px[2], 0.0625f);
        ASSERT_EQ(px[3], 1.0f);
    }
}

TEST_F(FloatTarget, MultisampledResolveKeepsFloatValues) {
    const Scene s = quads_scene();
    expect_formula(render_float(s, VK_SAMPLE_COUNT_4_BIT), s, "4x MSAA, per fragment");
}

TEST_F(FloatTarget, GouraudColoursAreNotClampedOnAFloatTarget) {
    const Scene s = quads_scene();
    expect_formula(render_float(s, VK_SAMPLE_COUNT_1_BIT, Variant::Gouraud), s, "1x, per vertex");
}

TEST_F(FloatTarget, EightBitTargetStillClampsAndRounds) {
    // The same scene into the 8-bit target: round(255 * clamp(v)), 255 where the formula is above 1,
    // per fragment and per vertex (the Gouraud clamp of an 8-bit target is GL's).
    const Scene s = quads_scene();
    for (const std::optional<Variant> v : {std::optional<Variant>{}, std::optional<Variant>{Variant::Gouraud}}) {
        const RgbaImage img = render(s, kSize, v);
        int saturated = 0, max_error = 0;
        for (const Interior& p : interior_pixels(s))
            for (int ch = 0; ch < 3; ++ch) {
                max_error = std::max(max_error, std::abs(int(img.pixel(p.x, p.y)[ch]) - int(to_unorm8(p.value[ch]))));
                saturated += p.value[ch] > 1.0 ? 1 : 0;
            }
        EXPECT_LE(max_error, 1);
        EXPECT_GT(saturated, 0);
    }
}

TEST_F(FloatTarget, ReadingTheOtherPrecisionIsALogicError) {
    const Scene s = quads_scene();
    HeadlessFrames frames(context(), kSize, VK_SAMPLE_COUNT_1_BIT, ColorPrecision::Float32);
    Renderer renderer(context(), frames.target().format());
    renderer.set_scene(s);
    frames.render_float(renderer, s.camera);
    EXPECT_THROW(frames.pixels(), std::logic_error);
    EXPECT_EQ(frames.target().format().color, VK_FORMAT_R32G32B32A32_SFLOAT);
    HeadlessFrames eight(context(), kSize);
    EXPECT_EQ(eight.target().format().color, VK_FORMAT_R8G8B8A8_UNORM);
}

}  // namespace
}  // namespace lambert
