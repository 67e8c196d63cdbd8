// The stability suite's lighting part: the double-precision reference shade() (math/reference.hpp)
// on the same stiff and extreme inputs that tests/test_extreme_lighting.cpp renders on the GPU.
// Every output must be finite and have the value docs/numerics.md states.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "math/reference.hpp"
#include "support/light_cases.hpp"

namespace lambert {
namespace {

using test::shiny;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Lighting one(const Light& l, glm::dvec3 ambient = {0.2, 0.2, 0.2}) {
    Lighting lighting;
    lighting.ambient = ambient;
    lighting.lights.push_back(l);
    return lighting;
}

Light point(glm::dvec3 p, glm::dvec3 k = {1, 0, 0}) {
    Light l;
    l.type = LightType::Point;
    l.position = p;
    l.attenuation = k;
    return l;
}

// The surface point at the origin facing +Z, viewed along `v`.
SurfacePoint at_origin(glm::dvec3 v = {0, 0, 1}) {
    SurfacePoint p;
    p.normal = {0, 0, 1};
    p.to_viewer = glm::normalize(v);
    return p;
}

void expect_finite(const glm::dvec3& c) {
    EXPECT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b)) << c.r << " " << c.g << " " << c.b;
}

void expect_near(const glm::dvec3& c, const glm::dvec3& want, double tol = 1e-12) {
    expect_finite(c);
    EXPECT_NEAR(c.r, want.r, tol);
    EXPECT_NEAR(c.g, want.g, tol);
    EXPECT_NEAR(c.b, want.b, tol);
}

const glm::dvec3 kAmbientOnly = glm::dvec3(0.5, 0.35, 0.25) * 0.2;

TEST(StabilityLighting, ShininessZeroToTenThousand) {
    // n = h exactly: S = 1 for every shininess (0^0 and 1^1e4 alike); 1 degree off: S = cos^e.
    const Light l = Light::directional({0, 0, 1}, {1, 1, 1});
    for (double e : {0.0, 1.0, 128.0, 1e4, 1e300}) {
        SCOPED_TRACE(e);
        expect_near(shade(shiny(e), one(l), at_origin()), kAmbientOnly + glm::dvec3(0.5, 0.35, 0.25) + 0.6);
        const double a = std::acos(-1.0) / 180.0;
        const glm::dvec3 c = shade(shiny(e), one(l), at_origin({2 * std::sin(a) * std::cos(a), 0, std::cos(2 * a)}));
        expect_near(c, kAmbientOnly + glm::dvec3(0.5, 0.35, 0.25) + 0.6 * (e == 0.0 ? 1.0 : std::pow(std::cos(a), e)), 1e-9);
    }
}

TEST(StabilityLighting, GrazingLightStepsAtNDotLZero) {
    // n.L = 0 exactly: no specular (f_i = 0) even though n.h = cos 45 degrees; n.L = 1e-300:
    // the diffuse is nothing and the highlight is all there.
    expect_near(shade(shiny(1.0), one(Light::directional({1, 0, 0}, {1, 1, 1})), at_origin()), kAmbientOnly);
    const glm::dvec3 c = shade(shiny(1.0), one(Light::directional({1, 0, 1e-300}, {1, 1, 1})), at_origin());
    expect_near(c, kAmbientOnly + 0.6 * std::sqrt(0.5));
}

TEST(StabilityLighting, LightOppositeTheViewerHasNoHalfVector) {
    // n.L > 0 but L = -v (the viewer behind the normal): h = 0, S = 0, no NaN. Phong: r.v = -1.
    SurfacePoint p = at_origin({0.3, 0.2, -1.0});
    const glm::dvec3 L = -p.to_viewer;
    // and 1e-7 off (|L + v| = 1e-7: below the 1e-6 of the convention, still S = 0)
    const glm::dvec3 L_off = glm::normalize(L + glm::dvec3(1e-7, 0, 0));
    const glm::dvec3 diffuse = glm::dvec3(0.5, 0.35, 0.25) * L.z;
    for (double e : {0.0, 16.0}) {
        expect_near(shade(shiny(e), one(Light::directional(L, {1, 1, 1})), p), kAmbientOnly + diffuse);
        expect_near(shade(shiny(e), one(Light::directional(L_off, {1, 1, 1})), p), kAmbientOnly + diffuse, 1e-6);
    }
    Lighting phong = one(Light::directional(L, {1, 1, 1}));
    phong.specular_model = SpecularModel::Phong;
    expect_near(shade(shiny(16.0), phong, p), kAmbientOnly + diffuse);
}

TEST(StabilityLighting, PointLightOnThePoint) {
    // d = 0: L = 0, so only the light's ambient term is left, times 1/k0; with k0 = 0 the factor
    // is the largest finite double (1/0 would make 0 * inf = NaN in a channel without ambient).
    Light l = point({0, 0, 0});
    l.ambient = {0.3, 0.3, 0.0};
    const glm::dvec3 light_ambient = glm::dvec3(0.5, 0.35, 0.25) * l.ambient;
    expect_near(shade(shiny(16.0), one(l), at_origin()), kAmbientOnly + light_ambient);
    l.attenuation = {0, 0, 1};
    const glm::dvec3 c = shade(shiny(16.0), one(l), at_origin());
    expect_finite(c);
    EXPECT_GT(c.r, 1e300);
    EXPECT_EQ(c.b, kAmbientOnly.b);  // 0 * DBL_MAX = 0
    EXPECT_EQ(to_unorm8(c.r), 255);
    // 1e-200 above it (d^2 underflows to 0, the direction survives: the reference scales by the
    // largest component as the shader's towards() does), k = [0, 0, 1]: 1/d^2 is 1/0, clamped to
    // DBL_MAX; times a term
    // above 1 the sum may still overflow to +inf (never NaN: the factor is finite and every
    // term is finite and >= 0), which stores 255 like any value above 1.
    l.position = {0, 0, 1e-200};
    l.ambient = {0, 0, 0};
    const glm::dvec3 near = shade(shiny(16.0), one(l), at_origin());
    for (int ch = 0; ch < 3; ++ch) {
        EXPECT_FALSE(std::isnan(near[ch]));
        EXPECT_GT(near[ch], 1e300);
        EXPECT_EQ(to_unorm8(near[ch]), 255);
    }
}

TEST(StabilityLighting, FarPointLightKeepsItsDirection) {
    // 1e20 and 1e200 away (|d|^2 would overflow a double; the scaled length does not): the
    // direction is the directional light's to 1e-12.
    const glm::dvec3 dir = glm::normalize(glm::dvec3(0.3, 0.4, 1.0));
    const glm::dvec3 want = shade(shiny(32.0), one(Light::directional(dir, {1, 1, 1})), at_origin({0.1, 0, 1}));
    for (double far : {1e20, 1e200}) expect_near(shade(shiny(32.0), one(point(far * dir)), at_origin({0.1, 0, 1})), want, 1e-12);
}

TEST(StabilityLighting, AttenuationAndRangeAtTheEndsOfTheExponentRange) {
    const glm::dvec3 lit = shade(shiny(16.0), one(point({0.2, -0.1, 1.0})), at_origin());
    struct Case {
        glm::dvec3 k;
        double range, scale;  // expected: ambient + scale * (lit - ambient)
    };
    const double d = glm::length(glm::dvec3(0.2, -0.1, 1.0));
    for (const Case& c : {Case{{0, 0, 1e30}, kInf, 1e-30 / (d * d)}, Case{{1e-30, 0, 0}, kInf, 1e30},
                          Case{{1, 0, 0}, 1e-30, 0.0}, Case{{1, 0, 0}, 1e30, 1.0}, Case{{1, 0, 0}, 1e-300, 0.0},
                          Case{{1e-300, 0, 0}, kInf, 1e300}}) {
        SCOPED_TRACE(c.k.x + c.k.z + c.range);
        Light l = point({0.2, -0.1, 1.0}, c.k);
        l.range = c.range;
        const glm::dvec3 got = shade(shiny(16.0), one(l), at_origin());
        expect_finite(got);
        for (int ch = 0; ch < 3; ++ch)
            EXPECT_NEAR(got[ch], kAmbientOnly[ch] + c.scale * (lit[ch] - kAmbientOnly[ch]), 1e-12 * std::max(1.0, c.scale));
    }
}

TEST(StabilityLighting, ZeroAndNaNDirectionsAreNoDirection) {
    // A directional light without a usable direction: n.L = 0, its ambient only.
    for (const glm::dvec3 dir : {glm::dvec3(0.0), glm::dvec3(kNaN, 0, 1), glm::dvec3(kInf, 0, 0)}) {
        Light l = Light::directional(dir, {1, 1, 1});
        l.ambient = {0.1, 0.2, 0.3};
        expect_near(shade(shiny(16.0), one(l), at_origin()), kAmbientOnly + glm::dvec3(0.5, 0.35, 0.25) * l.ambient);
    }
    // A spot axis without a direction: t = 0, outside any cone; cutoff 180 is no cone (factor 1).
    for (const glm::dvec3 axis : {glm::dvec3(0.0), glm::dvec3(kNaN, 0, -1)}) {
        Light s = point({0.1, 0.1, 1.5});
        s.type = LightType::Spot;
        s.spot_direction = axis;
        const glm::dvec3 as_point = shade(shiny(16.0), one(point({0.1, 0.1, 1.5})), at_origin());
        expect_near(shade(shiny(16.0), one(s), at_origin()), as_point);
        for (double cutoff : {30.0, 90.0}) {
            s.spot_cutoff = cutoff;
            s.spot_exponent = 8.0;
            expect_near(shade(shiny(16.0), one(s), at_origin()), kAmbientOnly);
            s.spot_inner_cutoff = cutoff / 2;
            expect_near(shade(shiny(16.0), one(s), at_origin()), kAmbientOnly);
            s.spot_inner_cutoff = 180.0;
        }
    }
}

}  // namespace
}  // namespace lambert
