// The numerical stability suite (src/analysis/normal_methods.hpp): prints the markdown table
// and holds lambert's normal matrix, model stack, camera-relative translation and shader twins
// to their thresholds, and checks that the baseline methods fail where they should (so the
// suite demonstrably tells the methods apart). Deterministic: fixed seed, own generator.
#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/mat3x3.hpp>

#include "analysis/depth_precision.hpp"
#include "analysis/normal_methods.hpp"
#include "math/model_stack.hpp"
#include "math/normal_matrix.hpp"

namespace lambert::analysis {
namespace {

constexpr uint64_t kSeed = 0x6c616d62657274ull;  // "lambert"
constexpr int kSamples = 20000;
constexpr double kEps = kFloatEps;

const std::string kA = to_string(NormalMethod::Mat3Model);
const std::string kB = to_string(NormalMethod::FloatInverseTranspose);
const std::string kC = to_string(NormalMethod::ShaderInverse);
const std::string kD = to_string(NormalMethod::Lambert);

// The row (name, method); a missing row fails the test and yields an all-NaN row.
StabilityRow find(const std::vector<StabilityRow>& rows, const std::string& name, const std::string& method) {
    for (const StabilityRow& r : rows)
        if (r.name == name && r.method == method) return r;
    ADD_FAILURE() << "no row '" << name << "' / '" << method << "'";
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return StabilityRow{"", name, method, 0, nan, nan, -1, -1, -1, 0.0};
}

// Lambert's method on a regular (rank 3) case: within 4 eps kappa, every result usable, no flips.
void expect_lambert_regular(const std::vector<StabilityRow>& rows, const std::string& name, double kappa) {
    SCOPED_TRACE(name);
    const StabilityRow r = find(rows, name, kD);
    EXPECT_LE(r.max_err, 4.0 * kEps * kappa);
    if (kappa <= 10.0) {
        EXPECT_LE(r.max_err, 1e-6);
    }
    EXPECT_EQ(r.nonfinite, 0);
    EXPECT_EQ(r.zero, 0);
    EXPECT_EQ(r.flips, 0);
}

void normals_thresholds(const std::vector<StabilityRow>& rows) {
    // (d) lambert: 4 eps kappa up to kappa = 1e7, at every magnitude, mirrored or not.
    const std::pair<const char*, double> kappas[] = {{"1", 1.0},    {"10", 10.0},  {"1e2", 1e2}, {"1e4", 1e4},
                                                     {"1e5", 1e5},  {"1e6", 1e6},  {"1e7", 1e7}};
    for (const auto& [name, kappa] : kappas) expect_lambert_regular(rows, std::string("kappa=") + name, kappa);
    for (const char* mag : {"1e-30", "1e-20", "1e-10", "1", "1e10", "1e20", "1e30"}) {
        expect_lambert_regular(rows, std::string("mag=") + mag, 1.0);
        expect_lambert_regular(rows, std::string("mag=") + mag + " kappa=1e4", 1e4);
    }
    expect_lambert_regular(rows, "mirror x (1 axis) kappa=1e2", 1e2);
    expect_lambert_regular(rows, "mirror xyz (3 axes) kappa=1e2", 1e2);
    // Beyond the float floor (eps * 1e8 ~ 6 rad) nothing is accurate, but nothing is NaN/Inf.
    for (const StabilityRow& r : rows) {
        if (r.group == "normals" && r.method == kD) {
            EXPECT_EQ(r.nonfinite, 0) << r.name;
        }
    }

    // Rank 2: the flattened plane's normal (as a line), exactly at det == 0 and with rounding.
    for (const char* name : {"rank 2 exact (R1*diag(1,s,0)) kappa=10",
                             "rank 2 rounded (R1*diag(1,s,0)*R2) kappa=10, rim excluded"}) {
        SCOPED_TRACE(name);
        const StabilityRow r = find(rows, name, kD);
        EXPECT_LE(r.max_err, 1e-6);
        EXPECT_EQ(r.nonfinite + r.zero, 0);
    }
    // Rank 1 (exact): the zero matrix, so the safe_normalize twin gives the zero normal.
    {
        const StabilityRow r = find(rows, "rank 1 exact (R1*diag(1,0,0))", kD);
        EXPECT_EQ(r.zero, r.samples);
        EXPECT_EQ(r.nonfinite, 0);
    }

    // The baselines fail where they should (measured, with margins of 3x or more).
    const StabilityRow a1 = find(rows, "kappa=1", kA), a2 = find(rows, "kappa=1e2", kA);
    EXPECT_LE(a1.max_err, 4.0 * kEps);  // mat3(model) is exact for rigid transforms...
    EXPECT_GT(a2.p99_err, 0.5);         // ...and wrong by ~pi/2 at kappa = 1e2 (measured 1.55)
    EXPECT_EQ(find(rows, "mag=1e-30", kA).nonfinite, kSamples);  // |v|^2 underflows: Inf
    EXPECT_EQ(find(rows, "mag=1e30", kA).zero, kSamples);        // |v|^2 overflows: 0
    for (const std::string& m : {kB, kC}) {
        SCOPED_TRACE(m);
        // Float inverses lose eps * kappa^2 in the weak direction, not eps * kappa.
        EXPECT_GT(find(rows, "kappa=1e2", m).max_err, 4.0 * kEps * 1e2);   // measured 13x the floor
        EXPECT_GT(find(rows, "kappa=1e4", m).max_err, 0.1);                // measured 0.5 rad
        EXPECT_GT(find(rows, "kappa=1e4", m).max_err, 100.0 * find(rows, "kappa=1e4", kD).max_err);
        EXPECT_GT(find(rows, "kappa=1e5", m).flips, kSamples / 100);      // measured 3.8%
        EXPECT_GT(find(rows, "kappa=1e6", m).flips, kSamples / 20);       // measured 17%
        EXPECT_GT(find(rows, "kappa=1e8", m).nonfinite, kSamples / 100);  // measured 2.4%
        for (const char* mag : {"mag=1e-30", "mag=1e-20", "mag=1e20", "mag=1e30"})
            EXPECT_EQ(find(rows, mag, m).nonfinite, kSamples) << mag;  // det over/underflows
        EXPECT_EQ(find(rows, "rank 2 exact (R1*diag(1,s,0)) kappa=10", m).nonfinite, kSamples);
        EXPECT_EQ(find(rows, "rank 1 exact (R1*diag(1,0,0))", m).nonfinite, kSamples);
    }
}

void other_thresholds(const std::vector<StabilityRow>& rows) {
    const std::string nested = "10,000 nested rotations composing to I (depth 5,000)";
    const StabilityRow drift = find(rows, nested, "lambert::ModelStack (double)");
    EXPECT_LE(drift.max_err, 1e-9);
    EXPECT_EQ(drift.nonfinite, 0);
    EXPECT_EQ(drift.flips, 0);  // 5,000 pops give back the identity bitwise
    EXPECT_GT(find(rows, nested, "float glm::mat4 (contrast)").max_err, 1e-6);  // measured 1.9e-5
    const StabilityRow pp = find(rows, "10,000 push + transform, then 10,000 pop", "lambert::ModelStack (double)");
    EXPECT_EQ(pp.flips, 0);
    EXPECT_EQ(pp.max_err, 0.0);

    const std::pair<const char*, double> naive_min[] = {{"1e6", 1e-3}, {"1e7", 1e-2}, {"1e8", 0.1}};
    for (const auto& [dist, min_err] : naive_min) {
        const std::string name = std::string("object at ") + dist + ", eye 10 away";
        SCOPED_TRACE(name);
        const StabilityRow rel = find(rows, name, "lambert::camera_relative then float");
        EXPECT_LE(rel.max_err, 4.0 * kEps);
        EXPECT_EQ(rel.nonfinite, 0);
        EXPECT_GT(find(rows, name, "float(model) - float(eye) (naive)").max_err, min_err);
    }

    for (const StabilityRow& r : rows) {
        if (r.group != "lighting") continue;
        SCOPED_TRACE(r.name);
        EXPECT_EQ(r.nonfinite, 0);
        EXPECT_EQ(r.flips, 0);  // never a negative diffuse factor, never a reversed normal
    }
    const std::string twin = "diffuse max(dot(L,N),0) twin";
    EXPECT_EQ(find(rows, "N.L = 0 exact (axis-aligned)", twin).zero, 24);
    EXPECT_EQ(find(rows, "N.L = -1e-7 exact (axis-aligned)", twin).zero, 24);
    const StabilityRow pos = find(rows, "N.L = +1e-7 exact (axis-aligned)", twin);
    EXPECT_EQ(pos.zero, 0);
    EXPECT_EQ(pos.max_err, 0.0);
    for (const char* t : {"0", "-1e-7", "+1e-7"}) {
        const StabilityRow r = find(rows, std::string("N.L = ") + t + " random orientation", twin);
        EXPECT_LE(r.max_err, 3.0 * kEps) << t;  // the float dot bound gamma_3
    }
    const std::string sn = "safe_normalize twin";
    for (const char* kind : {"unit", "unnormalized, len(v) in 1e-10..1e10"}) {
        const StabilityRow r = find(rows, std::string("safe_normalize: ") + kind, sn);
        EXPECT_EQ(r.zero, 0) << kind;
        EXPECT_LE(r.max_err, 4.0 * kEps) << kind;
    }
    for (const char* kind : {"tiny, len(v) in 1e-44..1e-15.1", "zero (+-0)", "huge, len(v) in 1e19.5..1e38 (dot(v,v) overflows)",
                             "NaN component", "Inf component"})
        EXPECT_EQ(find(rows, std::string("safe_normalize: ") + kind, sn).zero, kSamples) << kind;
}

TEST(Stability, TableAndThresholds) {
    const std::vector<StabilityRow> rows = run_stability_suite(kSeed, kSamples);
    std::cout << "\n## lambert numerical stability (seed 0x" << std::hex << kSeed << std::dec << ", " << kSamples
              << " samples per row)\n"
              << to_markdown(rows) << std::endl;
    normals_thresholds(rows);
    other_thresholds(rows);
}

TEST(Stability, Deterministic) {
    EXPECT_EQ(to_markdown(run_stability_suite(7, 300)), to_markdown(run_stability_suite(7, 300)));
}

// A model stack that scales two axes to 0 as its last transform: cof(A) is exactly zero, so
// the normal matrix is zero and the shader's safe_normalize yields the zero normal, not NaN.
TEST(Stability, Rank1ThroughTheModelStackIsTheZeroMatrix) {
    ModelStack st;
    st.rotate(0.7, {1.0, 2.0, 3.0});
    st.translate({4.0, 5.0, 6.0});
    st.scale({2.5, 0.0, 0.0});
    const NormalMatrix nm = st.normal();
    EXPECT_EQ(nm.cls, TransformClass::Singular);
    EXPECT_EQ(nm.matrix, glm::dmat3(0.0));
    const glm::vec3 n = safe_normalize(glm::mat3(nm.matrix) * glm::vec3(0.6f, 0.0f, 0.8f));
    EXPECT_EQ(n, glm::vec3(0.0f));
}

// When rotations follow the zero scale (A = R1 S R2), double rounding leaves cof(A) ~ 1e-17
// instead of 0; normal_matrix() must recognise that noise as rank <= 1, not rescale it.
TEST(Stability, Rank1WithRoundingIsTheZeroMatrix) {
    ModelStack st;
    st.rotate(0.7, {1.0, 2.0, 3.0});
    st.scale({2.5, 0.0, 0.0});
    st.rotate(-1.1, {3.0, -1.0, 2.0});
    EXPECT_EQ(st.normal().matrix, glm::dmat3(0.0));
}

// ---- depth: which float depth two parallel surfaces get (src/analysis/depth_precision.hpp) ----

constexpr double kAspect = 2.0;  // the GPU test's image (tests/test_depth_precision.cpp)
const double kInf = std::numeric_limits<double>::infinity();

const DepthRow& depth_row(const std::vector<DepthRow>& rows, DepthMapping m, double n, double f, double z) {
    for (const DepthRow& r : rows)
        if (r.mapping == m && r.z_near == n && r.z_far == f && r.distance == z) return r;
    ADD_FAILURE() << "no depth row " << to_string(m) << " near " << n << " far " << f << " distance " << z;
    static const DepthRow none{m, n, f, z, std::numeric_limits<double>::quiet_NaN(), 0.0};
    return none;
}

TEST(StabilityDepth, TableAndThresholds) {
    const std::vector<DepthRow> rows = run_depth_table(kAspect);
    std::cout << "\n## Depth: smallest relative gap between two parallel surfaces whose nearer one wins every pixel\n"
              << depth_table_markdown(rows) << std::endl;
    for (const DepthRow& r : rows) {
        SCOPED_TRACE(::testing::Message() << to_string(r.mapping) << " near " << r.z_near << " far " << r.z_far
                                          << " distance " << r.distance);
        // Every gap a few float steps above the bound is resolved, whatever the mapping: the
        // emulation is as good as the theory (the positions' own rounding is the 2^-23).
        for (double g : kDepthGaps)
            if (g >= 8.0 * (r.bound + 0x1.0p-23)) {
                EXPECT_TRUE(resolves(r.mapping, depth_camera(r.z_near, r.z_far), kAspect, r.distance, g)) << "gap " << g;
            }
        if (r.mapping == DepthMapping::Reverse) {
            // Reverse-Z: a relative gap of 1e-6 at every distance, near plane and far plane; the
            // bound is the float's relative spacing, independent of the distance.
            EXPECT_LE(r.smallest, 1e-6);
            EXPECT_LE(r.bound, 0x1.0p-23 * 1.01);
        }
    }
    // The conventional mapping spends the float's precision near depth 1: with near 1e-2 the
    // bound grows as 6e-8 z / near, and the emulation agrees within a float step or two.
    for (double f : {kDepthFiniteFar, kInf}) {
        SCOPED_TRACE(f);
        EXPECT_LE(depth_row(rows, DepthMapping::Conventional, 1e-2, f, 1e-2).smallest, 1e-6);
        EXPECT_GE(depth_row(rows, DepthMapping::Conventional, 1e-2, f, 1e3).smallest, 1e-3);
        EXPECT_NEAR(depth_row(rows, DepthMapping::Conventional, 1e-2, f, 1e3).bound, 0x1.0p-24 * 1e3 / 1e-2, 1e-3);
        for (double z : {1e5, 1e6, 1e7}) EXPECT_TRUE(std::isnan(depth_row(rows, DepthMapping::Conventional, 1e-2, f, z).smallest)) << z;
    }
    // The example of the issue that asked for reverse-Z: near 0.01, far 1e6, 0.5 units apart at 1,000.
    EXPECT_FALSE(resolves(DepthMapping::Conventional, depth_camera(1e-2, 1e6), kAspect, 1e3, 5e-4));
    EXPECT_TRUE(resolves(DepthMapping::Reverse, depth_camera(1e-2, 1e6), kAspect, 1e3, 5e-4));
}

// The mapping itself: 1 at the near plane, 0 at the far one, n / z with an infinite far plane;
// the conventional one the other way round. x, y and w do not depend on it.
TEST(StabilityDepth, ReverseZMapsNearToOneAndFarToZero) {
    const auto depth = [](DepthMapping m, const Camera& c, double z) {
        const glm::dvec4 clip = projection(c, 1.5, m) * glm::dvec4(0.0, 0.0, -z, 1.0);
        return clip.z / clip.w;
    };
    for (double n : {1e-3, 0.1, 2.0})
        for (double f : {50.0, 1e300, kInf}) {
            Camera c = depth_camera(n, f);
            SCOPED_TRACE(::testing::Message() << n << " " << f);
            EXPECT_NEAR(depth(DepthMapping::Reverse, c, n), 1.0, 1e-15);
            EXPECT_NEAR(depth(DepthMapping::Conventional, c, n), 0.0, 1e-15);
            EXPECT_NEAR(depth(DepthMapping::Reverse, c, 10.0 * n), std::isinf(f) ? 0.1 : n * (f - 10.0 * n) / (10.0 * n * (f - n)), 1e-15);
            if (!std::isinf(f)) {
                EXPECT_NEAR(depth(DepthMapping::Reverse, c, f), 0.0, 1e-12);
                EXPECT_NEAR(depth(DepthMapping::Conventional, c, f), 1.0, 1e-12);
            }
            const glm::dmat4 a = projection(c, 1.5), b = projection(c, 1.5, DepthMapping::Conventional);
            for (int col = 0; col < 4; ++col) {
                EXPECT_EQ(a[col].x, b[col].x);
                EXPECT_EQ(a[col].y, b[col].y);
                EXPECT_EQ(a[col].w, b[col].w);
            }
        }
}

// The twins keep GLSL's semantics, including the ones that make safe_normalize necessary.
TEST(Stability, ShaderTwinEdgeCases) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    for (const glm::vec3 v : {glm::vec3(0.0f), glm::vec3(-0.0f, 0.0f, -0.0f), glm::vec3(nan, 1.0f, 0.0f),
                              glm::vec3(inf, 0.0f, 0.0f), glm::vec3(1e-16f, 0.0f, 0.0f), glm::vec3(1e-40f, 1e-40f, 0.0f),
                              glm::vec3(1e20f, 0.0f, 0.0f), glm::vec3(-inf, inf, nan)}) {
        EXPECT_EQ(safe_normalize(v), glm::vec3(0.0f));
        EXPECT_EQ(diffuse_factor(glm::vec3(0.0f, 0.0f, 1.0f), safe_normalize(v)), 0.0f);
    }
    const glm::vec3 u = safe_normalize(glm::vec3(0.0f, 3e10f, -4e10f));
    EXPECT_EQ(u.x, 0.0f);
    EXPECT_NEAR(u.y, 0.6f, 2.0 * kEps);
    EXPECT_NEAR(u.z, -0.8f, 2.0 * kEps);
    EXPECT_TRUE(std::isnan(glsl_normalize(glm::vec3(0.0f)).x));  // plain normalize: NaN
    EXPECT_TRUE(std::isnan(glsl_max(nan, 0.0f)));                // max(NaN, 0) does not clamp
    EXPECT_FALSE(std::signbit(glsl_max(0.0f, -0.0f)));
    EXPECT_EQ(glsl_max(-0.0f, 0.0f), 0.0f);  // -0.0: equal to 0, adds nothing
    EXPECT_EQ(diffuse_factor({0.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 1e-7f}), 1e-7f);
    EXPECT_EQ(diffuse_factor({0.0f, 0.0f, 1.0f}, {1.0f, 0.0f, -1e-7f}), 0.0f);
}

}  // namespace
}  // namespace lambert::analysis
