// Stiff and extreme inputs of the classic model's terms on the GPU (docs/numerics.md states what
// the renderer does with each): shininess from 0 to 1e4, grazing light (the f_i step), L + v = 0,
// point lights on the surface and 1e20 away, attenuation and range that under- and overflow
// float, and zero or NaN light and spot directions (refused by the scene readers, but a Scene can
// hold them). Every pixel of every image is checked: against the double reference where it is
// smooth at pixel scale (within 1), against a stated value or floor elsewhere. Every image has a
// non-zero floor (scene ambient on a material with every channel > 0), so a NaN, which the UNORM
// attachment stores as 0, cannot pass as a dark pixel.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include <glm/geometric.hpp>

#include "math/model_stack.hpp"
#include "math/raycast.hpp"
#include "math/reference.hpp"
#include "math/reference_camera.hpp"
#include "scene/procedural.hpp"
#include "support/gpu_fixture.hpp"
#include "support/light_cases.hpp"

namespace lambert {
namespace {

using test::GpuTest;
using test::point_at;
using test::shiny;

constexpr Extent kSize{120, 90};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The quad [-1.5, 1.5] x [-1.1, 1.1] at z = 0 facing +Z, camera on +Z (tests/test_lighting_model.cpp).
// `flip_normals`: the mesh's normals point to -Z, away from the camera, on the front face.
Scene quad_scene(const Material& material, const Lighting& lighting, bool flip_normals = false) {
    Scene s;
    s.name = "quad";
    Mesh m = make_quad();
    if (flip_normals)
        for (glm::vec3& n : m.normals) n = -n;
    s.meshes.push_back(m);
    ModelStack stack;
    stack.scale({1.5, 1.1, 1.0});
    s.draws.push_back({0, stack.top(), material, false});
    s.lighting = lighting;
    s.camera.eye = {0.3, 0.2, 3.0};
    s.camera.target = {0.0, 0.0, 0.0};
    s.camera.z_near = 0.5;
    s.camera.z_far = 10.0;
    s.background = {0.0, 0.0, 1.0};
    return s;
}

Lighting one_light(const Light& l, glm::dvec3 ambient = {0.2, 0.2, 0.2}) { return test::lit_by(l, ambient); }

// The reference at a pixel position, or -1 off the quad. `flip`: the normal of flip_normals.
std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

glm::dvec3 reference_at(const Scene& s, double px, double py, bool flip = false) {
    const Draw& d = s.draws.at(0);
    const Ray ray = reference_ray(s.camera, kSize, px, py);
    const auto hit = intersect_quad(ray, d.model);
    if (!hit) return glm::dvec3(-1.0);
    SurfacePoint p;
    p.position = ray.origin + hit->t * ray.direction;
    p.normal = flip ? -hit->normal : hit->normal;
    p.to_viewer = s.lighting.viewer == ViewerModel::Local ? glm::normalize(s.camera.eye - p.position)
                                                          : glm::normalize(s.camera.eye - s.camera.target);
    return shade(d.material, s.lighting, p);
}

struct Check {
    int compared = 0;       // pixels compared with the reference
    int skipped = 0;        // pixels where the reference is not smooth at pixel scale
    int max_error = 0;      // over the compared pixels
    int below_floor = 0;    // covered pixels darker than `floor` in some channel (a NaN stores 0)
    int max_value = 0;      // brightest channel 0 over the covered pixels
};

// Every pixel whose 5x5 neighbourhood lies on the quad: against the reference at its centre,
// unless the reference changes by more than 1 within `smooth` pixels of it. Every covered
// pixel: not below `floor` (8-bit, per channel).
Check check_image(const RgbaImage& img, const Scene& s, glm::ivec3 floor, bool flip = false, double smooth = 0.01) {
    Check c;
    for (int y = 0; y < int(kSize.height); ++y)
        for (int x = 0; x < int(kSize.width); ++x) {
            const uint8_t* p = img.pixel(uint32_t(x), uint32_t(y));
            const bool background = p[0] == 0 && p[1] == 0 && p[2] == 255;
            if (!background) {
                for (int ch = 0; ch < 3; ++ch) c.below_floor += p[ch] + 1 < floor[ch];
                c.max_value = std::max<int>(c.max_value, p[0]);
            }
            if (x < 2 || y < 2 || x >= int(kSize.width) - 2 || y >= int(kSize.height) - 2) continue;
            bool inside = true;
            for (int dy = -2; dy <= 2 && inside; ++dy)
                for (int dx = -2; dx <= 2 && inside; ++dx) inside = reference_at(s, x + dx + 0.5, y + dy + 0.5, flip).x >= 0.0;
            if (!inside) continue;
            if (background) {  // the quad must cover it
                c.below_floor += 3;
                continue;
            }
            const glm::dvec3 v = reference_at(s, x + 0.5, y + 0.5, flip);
            bool jump = false;
            for (const glm::dvec2 o : {glm::dvec2(1, 0), glm::dvec2(-1, 0), glm::dvec2(0, 1), glm::dvec2(0, -1)}) {
                const glm::dvec3 w = reference_at(s, x + 0.5 + smooth * o.x, y + 0.5 + smooth * o.y, flip);
                for (int ch = 0; ch < 3; ++ch) jump = jump || std::abs(int(to_unorm8(w[ch])) - int(to_unorm8(v[ch]))) > 1;
            }
            if (jump) {
                ++c.skipped;
                continue;
            }
            for (int ch = 0; ch < 3; ++ch) c.max_error = std::max(c.max_error, std::abs(int(p[ch]) - int(to_unorm8(v[ch]))));
            ++c.compared;
        }
    return c;
}

// The darkest value each channel can take: emission + ambient_mat * scene ambient.
glm::ivec3 floor_of(const Scene& s) {
    const Material& m = s.draws.at(0).material;
    const glm::dvec3 f = m.emission + m.ambient * s.lighting.ambient;
    return {to_unorm8(f.r), to_unorm8(f.g), to_unorm8(f.b)};
}

class ExtremeLighting : public GpuTest {
protected:
    // Renders, checks, and asserts: no pixel below the floor, every compared pixel within 1.
    Check expect_reference(const Scene& s, const std::string& what, int min_compared = 3000, bool flip = false,
                           std::optional<Variant> variant = std::nullopt) {
        const RgbaImage img = render(s, kSize, variant);
        const Check c = check_image(img, s, floor_of(s), flip);
        EXPECT_GE(c.compared, min_compared) << what;
        EXPECT_LE(c.max_error, 1) << what;
        EXPECT_EQ(c.below_floor, 0) << what << ": a NaN or a negative term reached the image";
        const glm::ivec3 mid = centre(img);
        std::printf("[extreme] %-50s compared %4d, skipped %3d, max error %d, brightest %3d, centre %3d %3d %3d\n", what.c_str(),
                    c.compared, c.skipped, c.max_error, c.max_value, mid.x, mid.y, mid.z);
        return c;
    }
    static glm::ivec3 centre(const RgbaImage& img) {
        const uint8_t* p = img.pixel(kSize.width / 2, kSize.height / 2);
        return {p[0], p[1], p[2]};
    }
};

TEST_F(ExtremeLighting, ShininessFromZeroToTenThousand) {
    // A point light near the quad and a local viewer: the highlight sits where h = n. At 1e4 it
    // is max(n.h, 0)^1e4 ~ exp(-5000 theta^2), a few pixels wide here. Every pixel is compared
    // with the reference at its centre (pow of a float n.h near 1 is still within 1 of it), and
    // the peak must reach a pixel.
    for (const double shininess : {0.0, 1.0, 128.0, 1e4}) {
        SCOPED_TRACE(shininess);
        const Scene s = quad_scene(shiny(shininess), one_light(point_at({0.1, 0.05, 1.2})));
        const Check c = expect_reference(s, "shininess " + num(shininess));
        if (shininess == 1e4) {
            EXPECT_GT(c.max_value, to_unorm8(0.5 * 0.9 + 0.5 * 0.2));  // the highlight reached a pixel
        }
    }
}

TEST_F(ExtremeLighting, GrazingLightStepsAtNDotLZero) {
    // A directional light tilted from the normal by 90 - delta degrees. The specular term is
    // gated by f_i = [n.L > 0]: at delta = +0.01 degree n.L = 1.7e-4, the diffuse is nothing
    // but the highlight is the full S (h is far from tangent); at 0 and below, ambient only.
    Material m = shiny(4.0);
    for (const double delta : {1.0, 0.01, 1e-4, 0.0, -1e-4, -0.01, -1.0}) {
        SCOPED_TRACE(delta);
        const double a = (90.0 - delta) * std::numbers::pi / 180.0;
        Light l = Light::directional({std::sin(a), 0.0, std::cos(a)}, {0.8, 0.8, 0.8});
        if (delta == 0.0) l.direction = {1.0, 0.0, 0.0};  // exactly in the plane, exactly n.L = 0
        const Scene s = quad_scene(m, one_light(l));
        expect_reference(s, "grazing, 90 - " + num(delta) + " deg");
        const RgbaImage img = render(s, kSize);
        const glm::ivec3 c = centre(img);
        if (delta > 0.0) {
            EXPECT_GT(c.x, to_unorm8(0.5 * 0.2) + 20);  // the highlight is there
        } else {
            EXPECT_NEAR(c.x, to_unorm8(0.5 * 0.2), 1);  // ambient only
        }
    }
}

TEST_F(ExtremeLighting, LightOppositeTheViewerGivesNoHighlight) {
    // Normals pointing away from the camera (n.v < 0), an infinite viewer and a directional light
    // exactly opposite it: n.L > 0, so f_i = 1, but L + v = 0 everywhere: Blinn-Phong's half
    // vector does not exist and S = 0 (the reference's convention). Diffuse and ambient only.
    Lighting l;
    l.ambient = {0.2, 0.2, 0.2};
    l.viewer = ViewerModel::Infinite;
    Scene probe = quad_scene(shiny(16.0), l);
    l.lights.push_back(Light::directional(-(probe.camera.eye - probe.camera.target), {0.8, 0.8, 0.8}));
    for (const double shininess : {0.0, 16.0}) {
        SCOPED_TRACE(shininess);
        const Scene s = quad_scene(shiny(shininess), l, true);
        expect_reference(s, "L + v = 0, shininess " + num(shininess), 3000, true);
        const glm::ivec3 c = centre(render(s, kSize));
        const double n_dot_l = glm::normalize(s.camera.eye - s.camera.target).z;
        EXPECT_NEAR(c.x, to_unorm8(0.5 * 0.2 + 0.5 * 0.8 * n_dot_l), 1);
    }
    l.specular_model = SpecularModel::Phong;  // r = -v there: r.v = -1, S = 0 without any special case
    expect_reference(quad_scene(shiny(16.0), l, true), "phong, L = -v", 3000, true);
}

TEST_F(ExtremeLighting, PointLightAlmostOnTheSurface) {
    // 1e-3 above the quad's centre: d -> 0 under the light. k = [1, 0, 0]: n.L -> 1, the full
    // diffuse and highlight; k = [0, 0, 1]: 1/d^2 = 1e6 there, every channel saturates.
    for (const glm::dvec3 k : {glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1)}) {
        SCOPED_TRACE(k.z);
        const Scene s = quad_scene(shiny(16.0), one_light(point_at({0.0, 0.0, 1e-3}, k)));
        expect_reference(s, "light 1e-3 above, k2 = " + num(k.z));
    }
}

TEST_F(ExtremeLighting, PointLightExactlyAtAVertex) {
    // Shaded per vertex (Gouraud), the corner (1.5, 1.125, 0) is lit by a light at exactly its
    // position: d = 0, L has no direction (towards() gives L = 0), so only the light's ambient
    // term is left there, times 1/k0 = 1 or, with k = [0, 0, 1], times the largest finite
    // float (3.4e38, not 1/0: 0 * inf would be NaN in the channel where the light's ambient is 0).
    for (const glm::dvec3 k : {glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1)}) {
        SCOPED_TRACE(k.z);
        // Binary-exact eye, scale and light: the vertex's camera-relative position (1.25, 1, -3)
        // and the light's come out bit-identical in float, so d is exactly 0 there.
        Light light = point_at({1.5, 1.125, 0.0}, k);
        light.ambient = {0.3, 0.3, 0.0};
        Scene s = quad_scene(shiny(16.0), one_light(light));
        s.camera.eye = {0.25, 0.125, 3.0};
        s.draws[0].model = glm::dmat4(glm::dvec4(1.5, 0, 0, 0), glm::dvec4(0, 1.125, 0, 0), glm::dvec4(0, 0, 1, 0),
                                      glm::dvec4(0, 0, 0, 1));
        const RgbaImage img = render(s, kSize, Variant::Gouraud);
        const Check c = check_image(img, s, floor_of(s), false, 0.01);
        EXPECT_EQ(c.below_floor, 0) << "a NaN reached the image";
        EXPECT_GT(c.compared + c.skipped, 3000);
        // The corner's pixel (nearest the vertex): with k = [0, 0, 1] its red channel is the
        // saturated vertex's (and its neighbours' light), blue stays at the ambient floor.
        glm::dvec3 corner_ndc;
        {
            const glm::dvec4 clip = projection(s.camera, kSize.aspect()) * view_rotation(s.camera) *
                                    glm::dvec4(glm::dvec3(1.5, 1.125, 0.0) - s.camera.eye, 1.0);
            corner_ndc = glm::dvec3(clip) / clip.w;
        }
        // Two pixels inwards from the corner (top right in the image): on the quad.
        const int cx = int((corner_ndc.x * 0.5 + 0.5) * kSize.width) - 2;
        const int cy = int((corner_ndc.y * 0.5 + 0.5) * kSize.height) + 2;
        ASSERT_GE(reference_at(s, cx + 0.5, cy + 0.5).x, 0.0) << cx << "," << cy;
        const uint8_t* p = img.pixel(uint32_t(cx), uint32_t(cy));
        if (k.z == 1.0) {
            EXPECT_GE(p[0], 240) << cx << "," << cy;
        }
        EXPECT_GE(p[2], floor_of(s).z - 1) << cx << "," << cy;
    }
}

TEST_F(ExtremeLighting, PointLightFarAwayIsADirectionalLight) {
    // A point light 1e20 (and 1e30) away along `dir`: its direction must survive the float
    // subtraction and length (1e40 overflows float), so it lights like a directional light.
    const glm::dvec3 dir = glm::normalize(glm::dvec3(0.3, 0.4, 1.0));
    Light sun = Light::directional(dir, {0.9, 0.85, 0.8});
    sun.specular = {1.0, 1.0, 1.0};  // point_at's
    const Scene directional = quad_scene(shiny(32.0), one_light(sun));
    const RgbaImage want = render(directional, kSize);
    for (const double far : {1e20, 1e30}) {
        SCOPED_TRACE(far);
        const Scene s = quad_scene(shiny(32.0), one_light(point_at(far * dir)));
        expect_reference(s, "point light " + num(far) + " away");
        const RgbaImage got = render(s, kSize);
        int max_diff = 0;
        for (std::size_t i = 0; i < got.pixels.size(); ++i) max_diff = std::max(max_diff, std::abs(int(got.pixels[i]) - int(want.pixels[i])));
        EXPECT_LE(max_diff, 1);
    }
}

TEST_F(ExtremeLighting, AttenuationThatUnderAndOverflowsFloat) {
    const glm::dvec3 at{0.2, -0.1, 1.0};
    struct Case {
        glm::dvec3 k;
        double range;
        const char* what;
    };
    const double inf = std::numeric_limits<double>::infinity();
    for (const Case& c : {Case{{0, 0, 1e30}, inf, "k2 = 1e30: att 1e-30, the light is gone"},
                          Case{{1, 0, 1e30}, inf, "k0 = 1, k2 = 1e30"},
                          Case{{1e-30, 0, 0}, inf, "k0 = 1e-30: att 1e30, saturates where lit"},
                          Case{{1, 0, 0}, 1e-30, "range 1e-30: (d/range)^4 overflows, window 0"},
                          Case{{1, 0, 0}, 1e30, "range 1e30: (d/range)^4 underflows, window 1"},
                          Case{{0, 0, 1e30}, 1e30, "both"}}) {
        SCOPED_TRACE(c.what);
        Light l = point_at(at, c.k);
        l.range = c.range;
        const Scene s = quad_scene(shiny(16.0), one_light(l));
        expect_reference(s, c.what);
        const glm::ivec3 mid = centre(render(s, kSize));
        if (c.k.z == 1e30 || c.range == 1e-30) {
            EXPECT_NEAR(mid.x, to_unorm8(0.5 * 0.2), 1);  // ambient only
        }
        if (c.k.x == 1e-30) {
            EXPECT_EQ(mid, glm::ivec3(255, 255, 255));
        }
    }
    // k = [1e-30, 0, 0] with the light 1e20 away: q = 1e-30, att 1e30 times a direction that
    // survived: still saturated, and the unlit side (n.L < 0) still exactly ambient.
    for (const double z : {1e20, -1e20}) {
        const Scene s = quad_scene(shiny(16.0), one_light(point_at({0.0, 0.0, z}, {1e-30, 0, 0})));
        expect_reference(s, "k0 = 1e-30, 1e20 away, z = " + num(z));
    }
}

TEST_F(ExtremeLighting, ZeroAndNaNDirectionsLightNothingButAmbient) {
    // Scene files refuse these; a Scene struct can hold them. The renderer treats a direction
    // without a usable length as no direction at all (as the reference does): a directional light
    // with direction 0 or NaN has n.L = 0 and lights with its ambient only; a spot light whose axis
    // is 0 or NaN has t = 0: with a cone (cutoff <= 90) that is outside it, so nothing; with
    // cutoff 180 (no cone) the spot factor is 1 (0^0 = 1) and it lights as a point light.
    Material m = shiny(16.0);
    for (const glm::dvec3 dir : {glm::dvec3(0.0), glm::dvec3(kNaN, 0.0, 1.0), glm::dvec3(kNaN)}) {
        Light l = Light::directional(dir, {0.8, 0.8, 0.8});
        l.ambient = {0.1, 0.2, 0.3};
        const Scene s = quad_scene(m, one_light(l));
        expect_reference(s, "directional, direction " + num(dir.x) + " " + num(dir.y) + " " + num(dir.z));
        const glm::ivec3 c = centre(render(s, kSize));
        EXPECT_NEAR(c.x, to_unorm8(0.5 * (0.2 + 0.1)), 1);
        EXPECT_NEAR(c.z, to_unorm8(0.25 * (0.2 + 0.3)), 1);
    }
    for (const glm::dvec3 axis : {glm::dvec3(0.0), glm::dvec3(kNaN, 0.0, -1.0)})
        for (const double cutoff : {30.0, 90.0, 180.0})
            for (const bool smooth : {false, true}) {
                SCOPED_TRACE(cutoff + (smooth ? 1000 : 0));
                Light spot = point_at({0.1, 0.1, 1.5});
                spot.type = LightType::Spot;
                spot.spot_direction = axis;
                spot.spot_cutoff = cutoff;
                spot.spot_exponent = cutoff == 180.0 ? 0.0 : 8.0;
                if (smooth && cutoff != 180.0) spot.spot_inner_cutoff = cutoff / 2;
                const Scene s = quad_scene(m, one_light(spot));
                expect_reference(s, "spot axis " + num(axis.x) + ", cutoff " + num(cutoff) + (smooth ? " smooth" : ""));
                const glm::ivec3 c = centre(render(s, kSize));
                if (cutoff == 180.0) {
                    EXPECT_GT(c.x, to_unorm8(0.5 * 0.2) + 50);  // lit as a point light
                } else {
                    EXPECT_NEAR(c.x, to_unorm8(0.5 * 0.2), 1);  // outside the cone
                }
            }
}

}  // namespace
}  // namespace lambert
