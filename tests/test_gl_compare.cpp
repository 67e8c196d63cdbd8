// lambert's per-vertex mode (the forced `gouraud` variant) against OpenGL fixed-function lighting
// run by Mesa through OSMesa (support/gl_fixed_function.hpp): the same Scene, pixel by pixel,
// within 1 in 8-bit units wherever both images show a surface away from its silhouette (no
// background pixel in the 3 x 3 neighbourhood of either image).
//
// The first cases use the lecture's model (ambient and the diffuse term of directional lights,
// Material::colored); GlCompare.FullModel* cover the rest of the classic model: specular
// (Blinn-Phong, local and infinite viewer), point and spot lights, emission, per-light ambient,
// and vertex colours above 1, which both clamp per vertex before interpolating.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "math/model_stack.hpp"
#include "math/reference.hpp"
#include "scene/procedural.hpp"
#include "support/gl_fixed_function.hpp"
#include "support/gpu_fixture.hpp"

namespace lambert {
namespace {

constexpr Extent kSize{192, 144};
constexpr int kMinCompared = 4000;  // of 27,648 pixels; the scenes cover about a quarter

// Magenta: no surface colour of these scenes has a green channel of 0.
constexpr glm::dvec3 kBackground{1.0, 0.0, 1.0};

class GlCompare : public test::GpuTest {
protected:
    struct Stats {
        int compared = 0;
        int max_error = 0;
        double rms = 0.0;
        int over_one = 0;  // channels off by more than 1
        int worst_x = -1, worst_y = -1;
    };

    static bool is_background(const RgbaImage& img, int x, int y) {
        const uint8_t* p = img.pixel(uint32_t(x), uint32_t(y));
        return p[0] == to_unorm8(kBackground.r) && p[1] == to_unorm8(kBackground.g) && p[2] == to_unorm8(kBackground.b);
    }

    static Stats compare(const RgbaImage& a, const RgbaImage& b) {
        Stats s;
        double sum_sq = 0.0;
        int channels = 0;
        for (int y = 1; y + 1 < int(a.height); ++y)
            for (int x = 1; x + 1 < int(a.width); ++x) {
                bool near_background = false;
                for (int dy = -1; dy <= 1 && !near_background; ++dy)
                    for (int dx = -1; dx <= 1 && !near_background; ++dx)
                        near_background = is_background(a, x + dx, y + dy) || is_background(b, x + dx, y + dy);
                if (near_background) continue;
                ++s.compared;
                for (int c = 0; c < 3; ++c) {
                    const int e = std::abs(int(a.pixel(uint32_t(x), uint32_t(y))[c]) - int(b.pixel(uint32_t(x), uint32_t(y))[c]));
                    if (e > s.max_error) {
                        s.max_error = e;
                        s.worst_x = x;
                        s.worst_y = y;
                    }
                    s.over_one += e > 1;
                    sum_sq += double(e) * e;
                    ++channels;
                }
            }
        s.rms = channels ? std::sqrt(sum_sq / channels) : 0.0;
        return s;
    }

    // Renders `scene` both ways and requires agreement within 1 on a substantial interior.
    void expect_match(const Scene& scene, const char* what) {
        const RgbaImage lambert_image = render(scene, kSize, Variant::Gouraud);
        const RgbaImage gl_image = test::render_fixed_function(scene, kSize.width, kSize.height);
        const Stats s = compare(lambert_image, gl_image);
        std::printf("[gl-compare] %s: %d pixels compared, max error %d, RMS %.3f, %d channels off by more than 1\n",
                    what, s.compared, s.max_error, s.rms, s.over_one);
        EXPECT_GE(s.compared, kMinCompared) << what;
        EXPECT_LE(s.max_error, 1) << what << ": worst at pixel (" << s.worst_x << ", " << s.worst_y << "): lambert "
                                  << pixel_text(lambert_image, s.worst_x, s.worst_y) << ", GL "
                                  << pixel_text(gl_image, s.worst_x, s.worst_y);
    }

    static std::string pixel_text(const RgbaImage& img, int x, int y) {
        if (x < 0) return "-";
        const uint8_t* p = img.pixel(uint32_t(x), uint32_t(y));
        return std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]);
    }
};

// Two tessellated ellipsoids: rotated and non-uniformly scaled, and the same mirrored (det < 0).
// `a` and `b` are their materials; `segments` around, half as many rings.
Scene ellipsoids(const Material& a, const Material& b, const Lighting& lighting, bool double_sided = false,
                 uint32_t segments = 40) {
    Scene s;
    s.name = "ellipsoids";
    s.meshes.push_back(make_sphere(segments, segments / 2));
    ModelStack st;
    st.push();
    st.translate({-1.15, 0.1, 0.0});
    st.rotate(0.5, {0.3, 1.0, 0.2});
    st.scale({0.75, 1.15, 0.6});
    s.draws.push_back({0, st.top(), a, double_sided});
    st.pop();
    st.push();
    st.translate({1.1, -0.1, 0.2});
    st.rotate(-0.8, {1.0, 0.4, 0.0});
    st.scale({-1.0, 0.65, 0.85});  // mirrored
    s.draws.push_back({0, st.top(), b, double_sided});
    st.pop();
    s.lighting = lighting;
    s.camera.eye = {0.2, 0.7, 5.0};
    s.camera.target = {0.0, 0.0, 0.0};
    s.background = kBackground;
    return s;
}

Lighting one_directional() {
    Lighting l;
    l.ambient = {0.15, 0.15, 0.15};
    l.lights.push_back(Light::directional({-0.4, 0.7, 0.6}, {0.8, 0.75, 0.7}));
    return l;
}

// ---- what lambert draws today: these pass now ----

TEST_F(GlCompare, DirectionalDiffuseOnEllipsoids) {
    // Highest vertex colour: 0.8 * (0.15 + 0.8) = 0.76, below 1.
    expect_match(ellipsoids(Material::colored({0.8, 0.45, 0.3}), Material::colored({0.25, 0.55, 0.8}), one_directional()),
                 "one directional light, diffuse");
}

TEST_F(GlCompare, TwoDirectionalLightsOnEllipsoids) {
    Lighting l;
    l.ambient = {0.1, 0.12, 0.1};
    l.lights.push_back(Light::directional({-0.4, 0.7, 0.6}, {0.5, 0.45, 0.4}));
    l.lights.push_back(Light::directional({0.8, -0.3, 0.4}, {0.2, 0.3, 0.45}));
    expect_match(ellipsoids(Material::colored({0.7, 0.6, 0.35}), Material::colored({0.35, 0.7, 0.6}), l),
                 "two directional lights, diffuse");
}

TEST_F(GlCompare, DoubleSidedEllipsoids) {
    expect_match(ellipsoids(Material::colored({0.8, 0.45, 0.3}), Material::colored({0.25, 0.55, 0.8}), one_directional(), true),
                 "one directional light, double-sided");
}

TEST_F(GlCompare, CoarseEllipsoids) {
    // Large triangles (12 x 6 segments): the colour interpolation across them must agree too.
    expect_match(ellipsoids(Material::colored({0.8, 0.45, 0.3}), Material::colored({0.25, 0.55, 0.8}), one_directional(),
                            false, 12),
                 "one directional light, 12 x 6 segments");
}

TEST_F(GlCompare, PerPixelModeIsTold) {
    // Negative control: lambert's per-pixel `full` variant on the coarse ellipsoids differs from
    // GL's per-vertex colours well beyond 1, so the agreement above is not the comparison going blind.
    const Scene s = ellipsoids(Material::colored({0.8, 0.45, 0.3}), Material::colored({0.25, 0.55, 0.8}), one_directional(),
                               false, 12);
    const Stats st = compare(render(s, kSize, Variant::Full), test::render_fixed_function(s, kSize.width, kSize.height));
    std::printf("[gl-compare] per-pixel `full` against GL: %d pixels compared, max error %d, RMS %.3f\n", st.compared,
                st.max_error, st.rms);
    EXPECT_GE(st.compared, kMinCompared);
    EXPECT_GE(st.max_error, 10);
}

// ---- the whole classic model: these need the extended renderer ----

Material shiny(const glm::dvec3& diffuse, double shininess) {
    Material m = Material::colored(diffuse);
    m.ambient = 0.6 * diffuse;
    m.specular = {0.5, 0.5, 0.45};
    m.shininess = shininess;
    return m;
}

TEST_F(GlCompare, FullModelSpecularLocalViewer) {
    for (double shininess : {8.0, 32.0, 128.0}) {
        Lighting l = one_directional();
        l.lights[0].diffuse = {0.5, 0.45, 0.45};
        l.lights[0].specular = {0.6, 0.6, 0.6};
        l.viewer = ViewerModel::Local;
        const std::string what = "Blinn-Phong, local viewer, shininess " + std::to_string(int(shininess));
        expect_match(ellipsoids(shiny({0.6, 0.35, 0.25}, shininess), shiny({0.2, 0.4, 0.6}, shininess), l), what.c_str());
    }
}

TEST_F(GlCompare, FullModelSpecularInfiniteViewer) {
    for (double shininess : {8.0, 32.0, 128.0}) {
        Lighting l = one_directional();
        l.lights[0].diffuse = {0.5, 0.45, 0.45};
        l.lights[0].specular = {0.6, 0.6, 0.6};
        l.viewer = ViewerModel::Infinite;
        const std::string what = "Blinn-Phong, infinite viewer, shininess " + std::to_string(int(shininess));
        expect_match(ellipsoids(shiny({0.6, 0.35, 0.25}, shininess), shiny({0.2, 0.4, 0.6}, shininess), l), what.c_str());
    }
}

TEST_F(GlCompare, FullModelPointLightAttenuation) {
    Lighting l;
    l.ambient = {0.1, 0.1, 0.1};
    Light p;
    p.type = LightType::Point;
    p.position = {0.0, 1.5, 2.0};
    p.diffuse = {0.9, 0.85, 0.8};
    p.specular = {0.5, 0.5, 0.5};
    p.attenuation = {1.0, 0.1, 0.02};
    l.lights.push_back(p);
    expect_match(ellipsoids(shiny({0.7, 0.4, 0.3}, 20.0), shiny({0.3, 0.5, 0.7}, 20.0), l), "point light, attenuation 1, 0.1, 0.02");
}

TEST_F(GlCompare, FullModelSpotLight) {
    Lighting l;
    l.ambient = {0.1, 0.1, 0.1};
    Light sp;
    sp.type = LightType::Spot;
    sp.position = {0.0, 0.8, 3.0};
    sp.spot_direction = glm::dvec3(-0.3, -0.1, 0.0) - sp.position;  // the cone's edge crosses both
    sp.spot_cutoff = 30.0;
    sp.spot_exponent = 10.0;
    sp.diffuse = {0.9, 0.9, 0.8};
    sp.specular = {0.4, 0.4, 0.4};
    l.lights.push_back(sp);
    expect_match(ellipsoids(shiny({0.7, 0.45, 0.3}, 16.0), shiny({0.3, 0.5, 0.7}, 16.0), l), "spot light, cutoff 30, exponent 10");
}

TEST_F(GlCompare, FullModelEmission) {
    Material a = Material::colored({0.5, 0.3, 0.2});
    a.emission = {0.2, 0.05, 0.1};
    Material b = Material::colored({0.2, 0.3, 0.5});
    b.emission = {0.0, 0.15, 0.2};
    expect_match(ellipsoids(a, b, one_directional()), "emission");
}

TEST_F(GlCompare, FullModelPerLightAmbient) {
    Lighting l = one_directional();
    l.ambient = {0.05, 0.05, 0.05};
    l.lights[0].ambient = {0.25, 0.2, 0.15};
    Material a = Material::colored({0.6, 0.4, 0.3});
    a.ambient = {0.9, 0.3, 0.5};  // differs from diffuse
    Material b = Material::colored({0.3, 0.4, 0.6});
    b.ambient = {0.2, 0.8, 0.4};
    expect_match(ellipsoids(a, b, l), "per-light ambient, ambient != diffuse");
}

TEST_F(GlCompare, FullModelDirectionalAndSpot) {
    Lighting l;
    l.ambient = {0.08, 0.08, 0.08};
    l.lights.push_back(Light::directional({0.7, 0.4, 0.5}, {0.35, 0.35, 0.4}));
    Light p;
    p.type = LightType::Point;
    p.position = {-2.0, 1.0, 1.5};
    p.diffuse = {0.6, 0.5, 0.3};
    p.specular = {0.4, 0.4, 0.3};
    p.attenuation = {0.8, 0.05, 0.01};
    l.lights.push_back(p);
    Light sp;
    sp.type = LightType::Spot;
    sp.position = {1.5, 2.0, 2.0};
    sp.spot_direction = glm::dvec3(1.1, -0.1, 0.2) - sp.position;
    sp.spot_cutoff = 25.0;
    sp.spot_exponent = 5.0;
    sp.diffuse = {0.3, 0.4, 0.5};
    l.lights.push_back(sp);
    expect_match(ellipsoids(shiny({0.6, 0.4, 0.3}, 24.0), shiny({0.3, 0.5, 0.6}, 24.0), l), "directional, point and spot lights");
}

TEST_F(GlCompare, FullModelVertexColoursAboveOne) {
    // Bright enough that many vertex colours exceed 1: GL clamps them before interpolating.
    Lighting l = one_directional();
    l.lights[0].diffuse = {2.2, 1.8, 1.6};
    l.lights[0].specular = {1.0, 1.0, 1.0};
    expect_match(ellipsoids(shiny({0.8, 0.5, 0.35}, 12.0), shiny({0.35, 0.6, 0.8}, 12.0), l), "vertex colours above 1");
}

}  // namespace
}  // namespace lambert
