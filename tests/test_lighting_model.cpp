// The whole classic model on the GPU against the double-precision reference (math/reference.hpp),
// term by term and together. Flat quads, shaded per fragment: the plane's normal is exact at every
// pixel and positions interpolate exactly, so no tessellation error enters and every interior
// pixel must be within 1 of round(255 * clamp(c)). Pixels where the reference itself jumps by
// more than 1 within a hundredth of a pixel (a spot cone's hard edge) are not compared.
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "math/model_stack.hpp"
#include "math/raycast.hpp"
#include "math/reference.hpp"
#include "math/reference_camera.hpp"
#include "render/shader_features.hpp"
#include "scene/draw_list.hpp"
#include "scene/procedural.hpp"
#include "support/gpu_fixture.hpp"
#include "support/light_cases.hpp"

namespace lambert {
namespace {

using test::GpuTest;
using test::point_at;
using test::shiny;

constexpr Extent kSize{120, 90};

// A quad of half-size 1.5 x 1.1 at the origin facing +Z (turned by `yaw` about Y), camera on +Z.
Scene quad_scene(const Material& material, const Lighting& lighting, double yaw = 0.0, glm::dvec3 scale = {1.5, 1.1, 1.0},
                 bool double_sided = false) {
    Scene s;
    s.name = "quad";
    s.meshes.push_back(make_quad());
    ModelStack stack;
    stack.rotate(yaw, {0.0, 1.0, 0.0});
    stack.scale(scale);
    s.draws.push_back({0, stack.top(), material, double_sided});
    s.lighting = lighting;
    s.camera.eye = {0.3, 0.2, 3.0};
    s.camera.target = {0.0, 0.0, 0.0};
    s.camera.z_near = 0.5;
    s.camera.z_far = 10.0;
    s.background = {0.0, 0.0, 0.0};
    return s;
}

struct Comparison {
    int compared = 0;
    int skipped_edges = 0;
    int max_error = 0;
    double sum_sq = 0.0;
    double rms() const { return compared ? std::sqrt(sum_sq / (3.0 * compared)) : 0.0; }
};

glm::dvec3 reference_at(const Scene& s, double px, double py, bool* hit_front = nullptr) {
    const Draw& d = s.draws.at(0);
    const Ray ray = reference_ray(s.camera, kSize, px, py);
    const auto hit = intersect_quad(ray, d.model);
    if (!hit) return glm::dvec3(-1.0);
    if (hit_front) *hit_front = hit->front;
    SurfacePoint p;
    p.position = ray.origin + hit->t * ray.direction;
    p.normal = hit->normal;  // faces the ray origin's side
    p.to_viewer = s.lighting.viewer == ViewerModel::Local ? glm::normalize(s.camera.eye - p.position)
                                                          : glm::normalize(s.camera.eye - s.camera.target);
    return shade(d.material, s.lighting, p);
}

// Every pixel whose 5x5 neighbourhood lies on the quad, against the reference at its centre.
Comparison compare(const RgbaImage& img, const Scene& s) {
    Comparison c;
    for (int y = 2; y < int(kSize.height) - 2; ++y)
        for (int x = 2; x < int(kSize.width) - 2; ++x) {
            bool inside = true;
            for (int dy = -2; dy <= 2 && inside; ++dy)
                for (int dx = -2; dx <= 2 && inside; ++dx)
                    inside = reference_at(s, x + dx + 0.5, y + dy + 0.5).x >= 0.0;
            if (!inside) continue;
            const glm::dvec3 v = reference_at(s, x + 0.5, y + 0.5);
            bool edge = false;
            for (const glm::dvec2 o : {glm::dvec2(0.01, 0), glm::dvec2(-0.01, 0), glm::dvec2(0, 0.01), glm::dvec2(0, -0.01)}) {
                const glm::dvec3 w = reference_at(s, x + 0.5 + o.x, y + 0.5 + o.y);
                for (int ch = 0; ch < 3; ++ch) edge = edge || std::abs(int(to_unorm8(w[ch])) - int(to_unorm8(v[ch]))) > 1;
            }
            if (edge) {
                ++c.skipped_edges;
                continue;
            }
            const uint8_t* p = img.pixel(x, y);
            for (int ch = 0; ch < 3; ++ch) {
                const int e = std::abs(int(p[ch]) - int(to_unorm8(v[ch])));
                c.max_error = std::max(c.max_error, e);
                c.sum_sq += double(e) * e;
            }
            ++c.compared;
        }
    return c;
}

class LightingModel : public GpuTest {
protected:
    // Renders, compares, and returns the comparison; `what` names the case in failures.
    Comparison check(const Scene& s, const char* what, int min_compared = 3000) {
        const RgbaImage img = render(s, kSize);
        const Comparison c = compare(img, s);
        EXPECT_GE(c.compared, min_compared) << what;
        EXPECT_LE(c.max_error, 1) << what << ": rms " << c.rms();
        std::printf("[lighting-model] %s: %d pixels compared, max error %d, RMS %.3f, %d edge pixels skipped\n", what,
                    c.compared, c.max_error, c.rms(), c.skipped_edges);
        return c;
    }
    // The brightest pixel's position and value (channel 0).
    static std::pair<glm::ivec2, int> peak(const RgbaImage& img) {
        std::pair<glm::ivec2, int> best{{0, 0}, -1};
        for (int y = 0; y < int(kSize.height); ++y)
            for (int x = 0; x < int(kSize.width); ++x)
                if (img.pixel(x, y)[0] > best.second) best = {{x, y}, img.pixel(x, y)[0]};
        return best;
    }
};

Lighting one_light(const Light& l, glm::dvec3 ambient = {0.1, 0.1, 0.1}) { return test::lit_by(l, ambient); }

TEST_F(LightingModel, BlinnPhongHighlightsMatchTheReference) {
    for (double shininess : {8.0, 32.0, 128.0}) {
        const Scene s = quad_scene(shiny(shininess), one_light(Light::directional({0.3, 0.4, 1.0}, {0.8, 0.8, 0.8})));
        SCOPED_TRACE(shininess);
        check(s, "blinn-phong");
    }
}

TEST_F(LightingModel, HighlightPeaksWhereTheHalfVectorMeetsTheNormal) {
    // Infinite viewer and a directional light: h is constant, so a flat quad has no peak; with a
    // local viewer the highlight sits where normalize(L + v) = n. Find it in the reference and
    // in the image: the same pixel, the same value.
    const Scene s = quad_scene(shiny(64.0), one_light(Light::directional({-0.4, 0.3, 1.0}, {0.8, 0.8, 0.8}), {0, 0, 0}));
    const RgbaImage img = render(s, kSize);
    const auto [at, value] = peak(img);
    double best = -1.0;
    glm::ivec2 ref_at{0, 0};
    for (int y = 0; y < int(kSize.height); ++y)
        for (int x = 0; x < int(kSize.width); ++x) {
            const double v = reference_at(s, x + 0.5, y + 0.5).x;
            if (v > best) best = v, ref_at = {x, y};
        }
    EXPECT_LE(std::abs(at.x - ref_at.x), 1);
    EXPECT_LE(std::abs(at.y - ref_at.y), 1);
    EXPECT_NEAR(value, to_unorm8(best), 1);
    EXPECT_GT(value, to_unorm8(0.5 * 0.8 * 0.9));  // the highlight adds visibly to the diffuse
}

TEST_F(LightingModel, PhongAndInfiniteViewerMatchTheReference) {
    Lighting l = one_light(Light::directional({0.3, 0.4, 1.0}, {0.8, 0.8, 0.8}));
    l.specular_model = SpecularModel::Phong;
    check(quad_scene(shiny(32.0), l), "phong, local viewer");
    l.viewer = ViewerModel::Infinite;
    check(quad_scene(shiny(32.0), l), "phong, infinite viewer");
    l.specular_model = SpecularModel::BlinnPhong;
    check(quad_scene(shiny(32.0), l, 0.4), "blinn-phong, infinite viewer");
}

TEST_F(LightingModel, PhongAndBlinnPhongDiffer) {
    Lighting l = one_light(Light::directional({0.3, 0.4, 1.0}, {0.8, 0.8, 0.8}));
    const RgbaImage blinn = render(quad_scene(shiny(32.0), l), kSize);
    l.specular_model = SpecularModel::Phong;
    const RgbaImage phong = render(quad_scene(shiny(32.0), l), kSize);
    int different = 0;
    for (int y = 0; y < int(kSize.height); ++y)
        for (int x = 0; x < int(kSize.width); ++x) different += std::abs(blinn.pixel(x, y)[0] - phong.pixel(x, y)[0]) > 2;
    EXPECT_GT(different, 500);
}

TEST_F(LightingModel, PointLightAttenuatesWithDistance) {
    for (const glm::dvec3 k : {glm::dvec3(1, 0, 0), glm::dvec3(1, 0.1, 0.02), glm::dvec3(0, 0, 1), glm::dvec3(0.2, 0.5, 0)}) {
        SCOPED_TRACE(k.x * 1000 + k.y * 100 + k.z);
        check(quad_scene(shiny(16.0), one_light(point_at({0.4, -0.3, 1.2}, k))), "point light");
    }
}

TEST_F(LightingModel, SpotConeCutsAndFallsOff) {
    Light spot = point_at({0.0, 0.0, 2.0}, {1.0, 0.05, 0.0});
    spot.type = LightType::Spot;
    spot.spot_direction = {0.1, 0.05, -1.0};
    spot.spot_cutoff = 30.0;
    spot.spot_exponent = 10.0;
    const Scene s = quad_scene(shiny(16.0), one_light(spot));
    const Comparison c = check(s, "GL spot");
    EXPECT_GT(c.skipped_edges, 0);     // the cone's hard edge lies on the quad
    EXPECT_LT(c.skipped_edges, 400);   // ... and is a thin line
    spot.spot_inner_cutoff = 15.0;     // glTF's smooth edge instead of exponent falloff
    spot.spot_exponent = 0.0;
    check(quad_scene(shiny(16.0), one_light(spot)), "smooth spot");
    spot.spot_cutoff = 180.0;          // no cone: a point light, whatever the exponent
    spot.spot_inner_cutoff = 180.0;
    spot.spot_exponent = 50.0;
    Light point = spot;
    point.type = LightType::Point;
    EXPECT_EQ(render(quad_scene(shiny(16.0), one_light(spot)), kSize).pixels,
              render(quad_scene(shiny(16.0), one_light(point)), kSize).pixels);
}

TEST_F(LightingModel, RangeWindowEndsTheLight) {
    Light l = point_at({0.0, 0.0, 1.0}, {0.0, 0.0, 1.0});
    l.range = 1.6;
    const Scene s = quad_scene(shiny(8.0), one_light(l, {0, 0, 0}));
    check(s, "range");
    const RgbaImage img = render(s, kSize);
    EXPECT_EQ(img.pixel(3, 3)[0], 0);  // a corner of the quad lies beyond the range: black
}

TEST_F(LightingModel, EmissionAndLightAmbientAddUp) {
    Material m = shiny(20.0);
    m.emission = {0.05, 0.1, 0.15};
    m.ambient = {0.3, 0.2, 0.6};  // not the diffuse colour: the materials buffer holds both
    Light l = point_at({0.5, 0.5, 1.5}, {1.0, 0.2, 0.0});
    l.ambient = {0.2, 0.3, 0.1};
    check(quad_scene(m, one_light(l)), "emission + ambient");
}

TEST_F(LightingModel, NoHighlightFromALightBehindTheSurface) {
    // f_i = 0 when n.L <= 0: a light just behind the quad still makes n.h > 0 for a viewer in
    // front, and must add nothing (the reference, and GL, drop the whole specular term).
    const double a = 97.0 * std::numbers::pi / 180.0;
    const Scene s = quad_scene(shiny(2.0), one_light(Light::directional({std::sin(a), 0.0, std::cos(a)}, {0.9, 0.9, 0.9})));
    check(s, "light behind");
    const RgbaImage img = render(s, kSize);
    EXPECT_NEAR(img.pixel(kSize.width / 2, kSize.height / 2)[0], to_unorm8(0.5 * 0.1), 1);  // ambient only
}

TEST_F(LightingModel, ShininessZeroIsFullSpecularWhereLit) {
    // pow(0, 0) = 1 as in GL: with shininess 0 the specular term is specular_mat * specular_i
    // wherever n.L > 0.
    const Scene s = quad_scene(shiny(0.0), one_light(Light::directional({0.2, 0.1, 1.0}, {0.3, 0.3, 0.3}), {0, 0, 0}));
    check(s, "shininess 0");
    const RgbaImage img = render(s, kSize);
    const uint8_t* c = img.pixel(kSize.width / 2, kSize.height / 2);
    EXPECT_NEAR(c[0], to_unorm8(0.5 * 0.3 * glm::normalize(glm::dvec3(0.2, 0.1, 1.0)).z + 0.6 * 0.3), 1);
}

TEST_F(LightingModel, SeveralLightsOfEveryKindSum) {
    Lighting l;
    l.ambient = {0.05, 0.05, 0.05};
    l.lights.push_back(Light::directional({-0.5, 0.2, 1.0}, {0.3, 0.2, 0.1}));
    l.lights.push_back(point_at({0.8, 0.6, 1.0}, {1.0, 0.3, 0.1}));
    l.lights.push_back(point_at({-0.9, -0.4, 0.8}, {0.5, 0.0, 0.4}));
    Light spot = point_at({0.0, 0.5, 2.5}, {1.0, 0.0, 0.0});
    spot.type = LightType::Spot;
    spot.spot_direction = {0.0, -0.2, -1.0};
    spot.spot_cutoff = 25.0;
    spot.spot_exponent = 4.0;
    spot.diffuse = {0.2, 0.4, 0.6};
    l.lights.push_back(spot);
    check(quad_scene(shiny(24.0), l), "four lights");
}

TEST_F(LightingModel, MirroredScaledAndBackFacesMatchTheReference) {
    const Lighting l = one_light(point_at({0.3, 0.2, 1.5}, {1.0, 0.1, 0.1}));
    check(quad_scene(shiny(24.0), l, 0.3, {-1.5, 1.1, 1.0}), "mirrored");
    check(quad_scene(shiny(24.0), l, -0.5, {2.5, 0.6, 3.0}), "non-uniform scale");
    // Turned away from the camera and double-sided: the back is lit as the surface it is, so
    // its normal faces the viewer (and a light behind the camera reaches it).
    check(quad_scene(shiny(24.0), l, std::numbers::pi - 0.3, {1.5, 1.1, 1.0}, true), "back face");
}

// Leaving a term out changes no pixel: the chosen pipeline and the widest one (every term,
// input and buffer field on, the unused ones fed zeros) draw identical images.
TEST_F(LightingModel, TheChosenPipelineDrawsWhatTheWidestDraws) {
    Lighting spotlit = one_light(point_at({0.3, 0.2, 1.5}, {1.0, 0.1, 0.1}));
    spotlit.lights[0].type = LightType::Spot;
    spotlit.lights[0].spot_cutoff = 40.0;
    spotlit.lights[0].spot_exponent = 3.0;
    Scene sphere = quad_scene(Material::colored({0.7, 0.5, 0.3}), one_light(Light::directional({0.4, 0.6, 1.0}, {0.8, 0.8, 0.8})));
    sphere.meshes[0] = make_sphere(32, 16);
    const Scene cases[] = {
        quad_scene(Material::colored({0.8, 0.6, 0.4}), one_light(Light::directional({0.3, 0.4, 1.0}, {0.9, 0.8, 0.7}))),
        quad_scene(shiny(24.0), one_light(point_at({0.5, -0.4, 1.3}, {1.0, 0.2, 0.05}))),
        quad_scene(shiny(12.0), spotlit),
        sphere,
    };
    for (const Scene& s : cases)
        for (const std::optional<Variant> force : {std::optional<Variant>(), std::optional<Variant>(Variant::Gouraud)}) {
            SCOPED_TRACE(force ? "gouraud" : "chosen variant");
            ShaderFeatures chosen, widest;
            const RgbaImage a = render_with(s, kSize, [&](Renderer& r) { r.set_scene(s, force); },
                                            [&](const Renderer& r) { chosen = r.features().features; });
            const RgbaImage b = render_with(
                s, kSize,
                [&](Renderer& r) {
                    r.set_all_terms(true);
                    r.set_scene(s, force);
                },
                [&](const Renderer& r) { widest = r.features().features; });
            EXPECT_FALSE(chosen == widest);
            EXPECT_TRUE(widest.material_buffer && widest.emission && widest.light_ambient && widest.attenuation && widest.vertex_color);
            int lit = 0;
            for (std::size_t i = 0; i < a.pixels.size(); i += 4) lit += a.pixels[i] > 0;
            EXPECT_GT(lit, 1000);
            EXPECT_EQ(a.pixels, b.pixels);
        }
}

// A new lighting switches off what it no longer has (the viewer's toggles): the pipeline is
// specialized without the term, the uploaded materials stay, and the pixels are those of a scene
// that never had the term.
TEST_F(LightingModel, SetLightingLeavesOutWhatItSwitchesOff) {
    const Scene s = quad_scene(shiny(24.0), one_light(Light::directional({0.3, 0.4, 1.0}, {0.8, 0.8, 0.8})));
    Lighting dull = s.lighting;
    dull.lights[0].specular = glm::dvec3(0.0);
    ShaderFeatures after;
    const RgbaImage toggled = render_with(s, kSize, [&](Renderer& r) { r.set_lighting(dull); },
                                          [&](const Renderer& r) { after = r.features().features; });
    EXPECT_FALSE(after.specular);
    EXPECT_FALSE(after.world_position);   // no highlight: no view vector, no position
    EXPECT_TRUE(after.material_buffer);   // the uploaded materials stay
    Scene matte = s;
    matte.draws[0].material.specular = glm::dvec3(0.0);
    EXPECT_EQ(toggled.pixels, render(matte, kSize).pixels);

    Lighting dark = s.lighting;
    dark.lights[0].diffuse = glm::dvec3(0.0);
    render_with(s, kSize, [&](Renderer& r) { r.set_lighting(dark); }, [&](const Renderer& r) { after = r.features().features; });
    EXPECT_FALSE(after.diffuse);
    EXPECT_TRUE(after.specular);
}

// What the choice leaves out for the lecture's scene: no specular, no position, no buffer.
TEST(LightingModelFeatures, TheLecturesSceneUsesOnlyAmbientAndDiffuse) {
    const Scene s = quad_scene(Material::colored({0.8, 0.6, 0.4}), one_light(Light::directional({0, 0, 1}, {1, 1, 1})));
    const ShaderFeatures f = choose_features(prepare_draws(s), s.lighting, std::nullopt).features;
    EXPECT_TRUE(f.ambient);
    EXPECT_TRUE(f.diffuse);
    EXPECT_FALSE(f.specular);
    EXPECT_FALSE(f.emission);
    EXPECT_FALSE(f.light_ambient);
    EXPECT_FALSE(f.world_position);
    EXPECT_FALSE(f.material_buffer);
    EXPECT_EQ(f.directional, 1u);
    EXPECT_EQ(f.point + f.spot, 0u);
}

}  // namespace
}  // namespace lambert
