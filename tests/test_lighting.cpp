// Rendered pixels of flat quads against the lecture's formula, evaluated in double:
//     expected = round(255 * clamp(color * (ambient + diffuse * max(dot(N, L), 0))))
#include <cmath>
#include <numbers>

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

constexpr Extent kSize{96, 72};

// A quad filling the middle of the view, facing the camera (rotated by `yaw` about Y).
Scene quad_scene(const Lighting& lighting, double yaw = 0.0, glm::dvec3 color = {0.8, 0.6, 0.4}) {
    Scene s;
    s.name = "quad";
    s.meshes.push_back(make_quad());
    ModelStack stack;
    stack.rotate(yaw, {0.0, 1.0, 0.0});
    stack.scale({1.2, 0.9, 1.0});
    s.draws.push_back({0, stack.top(), Material::colored(color), false});
    s.lighting = lighting;
    s.camera.eye = {0.0, 0.0, 3.0};
    s.camera.target = {0.0, 0.0, 0.0};
    s.background = {0.0, 0.0, 1.0};
    return s;
}

struct Comparison {
    int interior = 0;   // pixels checked
    int max_error = 0;  // in 8-bit units
    int background_errors = 0;
};

// Compares every pixel whose 5x5 neighbourhood lies on the quad with the formula, and every
// pixel whose neighbourhood misses it with the background.
Comparison compare_with_formula(const RgbaImage& img, const Scene& s) {
    const Draw& d = s.draws.at(0);
    auto covered = [&](int x, int y) {
        return intersect_quad(reference_ray(s.camera, kSize, x + 0.5, y + 0.5), d.model).has_value();
    };
    Comparison c;
    for (int y = 2; y < int(kSize.height) - 2; ++y)
        for (int x = 2; x < int(kSize.width) - 2; ++x) {
            int hits = 0;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) hits += covered(x + dx, y + dy);
            const uint8_t* p = img.pixel(x, y);
            if (hits == 25) {
                const auto hit = intersect_quad(reference_ray(s.camera, kSize, x + 0.5, y + 0.5), d.model);
                const glm::dvec3 v = shade(d.material.diffuse, s.lighting.ambient, s.lighting.lights, hit->normal);
                for (int ch = 0; ch < 3; ++ch) c.max_error = std::max(c.max_error, std::abs(int(p[ch]) - int(to_unorm8(v[ch]))));
                ++c.interior;
            } else if (hits == 0) {
                for (int ch = 0; ch < 3; ++ch)
                    if (p[ch] != to_unorm8(s.background[ch])) ++c.background_errors;
            }
        }
    return c;
}

Lighting light_at(double degrees_from_normal, glm::dvec3 ambient, glm::dvec3 diffuse) {
    const double a = degrees_from_normal * std::numbers::pi / 180.0;
    Lighting l;
    l.ambient = ambient;
    l.lights.push_back(Light::directional(glm::dvec3(std::sin(a), 0.0, std::cos(a)), diffuse));
    return l;
}

TEST_F(GpuTest, QuadAtAKnownAngleMatchesTheFormula) {
    const Scene s = quad_scene(light_at(40.0, {0.1, 0.2, 0.05}, {0.9, 0.7, 1.0}));
    const RgbaImage img = render(s, kSize);
    const Comparison c = compare_with_formula(img, s);
    EXPECT_GT(c.interior, 1500);
    EXPECT_LE(c.max_error, 1);
    EXPECT_EQ(c.background_errors, 0);
    // The value itself, spelled out: 0.8 * (0.1 + 0.9 cos 40deg) = 0.6316 -> 161.
    const uint8_t* centre = img.pixel(kSize.width / 2, kSize.height / 2);
    EXPECT_NEAR(centre[0], 161, 1);
}

TEST_F(GpuTest, TurnedQuadMatchesTheFormula) {
    const Scene s = quad_scene(light_at(-25.0, {0.15, 0.15, 0.15}, {0.8, 0.8, 0.8}), 0.6);
    const Comparison c = compare_with_formula(render(s, kSize), s);
    EXPECT_GT(c.interior, 800);
    EXPECT_LE(c.max_error, 1);
    EXPECT_EQ(c.background_errors, 0);
}

TEST_F(GpuTest, LightFromBehindGivesAmbientOnly) {
    const Scene s = quad_scene(light_at(180.0 - 30.0, {0.25, 0.3, 0.35}, {1.0, 1.0, 1.0}));
    const RgbaImage img = render(s, kSize);
    const Comparison c = compare_with_formula(img, s);
    EXPECT_LE(c.max_error, 1);
    const uint8_t* centre = img.pixel(kSize.width / 2, kSize.height / 2);
    EXPECT_EQ(centre[0], to_unorm8(0.8 * 0.25));
    EXPECT_EQ(centre[1], to_unorm8(0.6 * 0.3));
    EXPECT_EQ(centre[2], to_unorm8(0.4 * 0.35));
}

TEST_F(GpuTest, ZeroAmbientGivesDiffuseOnly) {
    const Scene s = quad_scene(light_at(60.0, {0.0, 0.0, 0.0}, {1.0, 0.5, 0.25}));
    const RgbaImage img = render(s, kSize);
    const Comparison c = compare_with_formula(img, s);
    EXPECT_LE(c.max_error, 1);
    const uint8_t* centre = img.pixel(kSize.width / 2, kSize.height / 2);
    EXPECT_EQ(centre[0], to_unorm8(0.8 * 1.0 * 0.5));  // cos 60 = 0.5
}

TEST_F(GpuTest, ZeroDiffuseGivesAmbientOnlyInEveryVariant) {
    const Scene s = quad_scene(light_at(10.0, {0.3, 0.6, 0.9}, {0.0, 0.0, 0.0}));
    Variant chosen{};
    const RgbaImage img = render(s, kSize, std::nullopt, &chosen);
    EXPECT_EQ(chosen, Variant::Ambient);  // no diffuse light: no normals at all
    EXPECT_LE(compare_with_formula(img, s).max_error, 1);
    for (Variant v : {Variant::Rigid, Variant::Full}) {
        const RgbaImage other = render(s, kSize, v);
        EXPECT_EQ(other.pixels, img.pixels) << info(v).name;
    }
}

TEST_F(GpuTest, BackFacesAreCulledUnlessDoubleSided) {
    Scene s = quad_scene(light_at(0.0, {0.2, 0.2, 0.2}, {0.8, 0.8, 0.8}), std::numbers::pi);  // turned away
    const uint8_t* bg = nullptr;
    RgbaImage img = render(s, kSize);
    bg = img.pixel(kSize.width / 2, kSize.height / 2);
    EXPECT_EQ(bg[2], 255);  // culled: the blue background shows
    s.draws[0].double_sided = true;
    const RgbaImage two = render(s, kSize);
    // Seen from behind with the light behind the viewer: the back face is lit as a surface
    // facing the viewer, N = -n.
    const Comparison c = compare_with_formula(two, s);
    EXPECT_LE(c.max_error, 1);
    EXPECT_EQ(two.pixel(kSize.width / 2, kSize.height / 2)[0], to_unorm8(0.8 * (0.2 + 0.8)));
}

TEST_F(GpuTest, MirroredQuadIsDrawnAndLitLikeTheOriginal) {
    Scene s = quad_scene(light_at(35.0, {0.1, 0.1, 0.1}, {0.9, 0.9, 0.9}));
    const RgbaImage plain = render(s, kSize);
    s.draws[0].model = glm::scale(s.draws[0].model, glm::dvec3(-1.0, 1.0, 1.0));  // mirror in x
    Variant chosen{};
    const RgbaImage mirrored = render(s, kSize, std::nullopt, &chosen);
    EXPECT_EQ(chosen, Variant::Full);  // the quad is scaled non-uniformly
    EXPECT_EQ(mirrored.pixels, plain.pixels);  // the quad is symmetric in x
}

}  // namespace
}  // namespace lambert
