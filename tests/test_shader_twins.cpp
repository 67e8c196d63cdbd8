// The lighting rows of the stability suite (test_stability, docs/numerics.md) run float twins of
// the shader's functions on the CPU (analysis/normal_methods.hpp: diffuse_factor, safe_normalize).
// This test renders the same inputs through the real GLSL, per fragment and per vertex, and holds
// every interior pixel against the twins' prediction, so that "0 non-finite, 0 flips" is a
// statement about the shader and not only about its copies.
//
// How a pixel shows a number of 1e-7: a quad whose four vertex normals are all the row's n, one
// directional light along the row's L with a diffuse intensity of kGain = 4e6, a grey material of
// 0.5 and ambient 0.2. The pixel is 0.5 * (0.2 + kGain * factor): 26 for a factor of 0, 77 for
// +1e-7, and 0 for -1e-7 if the clamp max(n.L, 0) were missing (or the sign flipped).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include <glm/geometric.hpp>

#include "analysis/normal_methods.hpp"
#include "math/reference.hpp"
#include "scene/procedural.hpp"
#include "support/gpu_fixture.hpp"

namespace lambert {
namespace {

using test::GpuTest;
using analysis::diffuse_factor;
using analysis::safe_normalize;

constexpr Extent kSize{64, 48};
constexpr double kGain = 4e6;
constexpr double kGrey = 0.5, kAmbient = 0.2;

// The unit quad at the origin facing the camera, identity model (so the normal matrix is the
// identity and the normals reach the shader bit for bit), every vertex normal = n.
Scene twin_scene(const glm::vec3& n, const glm::vec3& l) {
    Scene s;
    s.name = "twin";
    Mesh m = make_quad();
    for (glm::vec3& v : m.normals) v = n;
    s.meshes.push_back(m);
    s.draws.push_back({0, glm::dmat4(1.0), Material::colored(glm::dvec3(kGrey)), false});
    s.lighting.ambient = glm::dvec3(kAmbient);
    s.lighting.lights.push_back(Light::directional(glm::dvec3(l), glm::dvec3(kGain)));
    s.lighting.lights[0].specular = glm::dvec3(0.0);
    s.camera.eye = {0.0, 0.0, 2.0};
    s.background = {0.0, 0.0, 1.0};
    return s;
}

class ShaderTwins : public GpuTest {
protected:
    // Largest difference of channel 0 between the centre 24 x 16 pixels (all on the quad) and
    // `expected`, per fragment and per vertex; a background pixel there counts as 255.
    int worst_error(const Scene& s, int expected) {
        int worst = 0;
        for (const std::optional<Variant> v : {std::optional<Variant>(), std::optional<Variant>(Variant::Gouraud)}) {
            const RgbaImage img = render(s, kSize, v);
            for (uint32_t y = kSize.height / 2 - 8; y < kSize.height / 2 + 8; ++y)
                for (uint32_t x = kSize.width / 2 - 12; x < kSize.width / 2 + 12; ++x) {
                    const uint8_t* p = img.pixel(x, y);
                    worst = std::max(worst, p[2] == 255 && p[0] == 0 ? 255 : std::abs(int(p[0]) - expected));
                }
        }
        return worst;
    }
    // The twins' prediction for normal n and light direction l at kGain, and the worst error.
    int error_against_twin(const glm::vec3& n, const glm::vec3& l, int* expected_out) {
        const float factor = diffuse_factor(l, safe_normalize(n));
        *expected_out = to_unorm8(kGrey * (kAmbient + kGain * double(factor)));
        return worst_error(twin_scene(n, l), *expected_out);
    }
};

TEST_F(ShaderTwins, AxisAlignedGrazingLightMatchesTheDiffuseTwin) {
    const int ambient_only = to_unorm8(kGrey * kAmbient);
    const int lit = to_unorm8(kGrey * (kAmbient + kGain * 1e-7));
    const char* names[] = {"0", "-1e-7", "+1e-7"};
    const float ts[] = {0.0f, -1e-7f, 1e-7f};
    for (int ti = 0; ti < 3; ++ti)
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j) {
                if (j == k) continue;
                for (const float sl : {1.0f, -1.0f})
                    for (const float sn : {1.0f, -1.0f}) {
                        // The row's inputs: L = sl e_k, N = t L + sn sqrt(1 - t^2) e_j, so dot(L, N) == t.
                        glm::vec3 l(0.0f), n(0.0f);
                        l[k] = sl;
                        n[k] = sl * ts[ti];
                        n[j] = sn * std::sqrt(1.0f - ts[ti] * ts[ti]);
                        int expected = 0;
                        const int err = error_against_twin(n, l, &expected);
                        SCOPED_TRACE(std::string("N.L = ") + names[ti] + ", k " + std::to_string(k) + ", j " + std::to_string(j));
                        EXPECT_EQ(expected, ti == 2 ? lit : ambient_only);  // the twin says what the row says
                        EXPECT_LE(err, 1);
                    }
            }
}

TEST_F(ShaderTwins, SafeNormalizeMatchesItsTwinOnEveryKindOfInput) {
    const glm::vec3 dir = glm::normalize(glm::vec3(0.3f, 0.4f, 0.866f));
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    struct Case {
        const char* kind;
        glm::vec3 n;
        bool usable;  // the twin gives a unit vector (else exactly zero)
    };
    const Case cases[] = {
        {"unit", dir, true},
        {"unnormalized 1e-10", 1e-10f * dir, true},
        {"unnormalized 1e-3", 1e-3f * dir, true},
        {"unnormalized 1e10", 1e10f * dir, true},
        {"tiny 1e-16", 1e-16f * dir, false},
        {"tiny 1e-20", 1e-20f * dir, false},
        {"tiny 1e-44 (denormal)", glm::vec3(1e-44f, 0.0f, 0.0f), false},
        {"zero", glm::vec3(0.0f), false},
        {"minus zero", glm::vec3(-0.0f, 0.0f, -0.0f), false},
        {"huge 1e20", 1e20f * dir, false},
        {"huge 1e38", 1e38f * dir, false},
        {"NaN component", glm::vec3(nan, 0.4f, 0.866f), false},
        {"Inf component", glm::vec3(inf, 0.0f, 0.0f), false},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.kind);
        // A light along dir at a gain that saturates nothing: diffuse intensity kGain * 1e-7 = 0.4.
        Scene s = twin_scene(c.n, dir);
        s.lighting.lights[0].diffuse = glm::dvec3(0.4);
        const float factor = diffuse_factor(dir, safe_normalize(c.n));
        EXPECT_EQ(factor > 0.5f, c.usable) << "the twin: factor " << factor;
        const int expected = to_unorm8(kGrey * (kAmbient + 0.4 * double(factor)));
        EXPECT_LE(worst_error(s, expected), 1)
            << "expected " << expected;
    }
}

}  // namespace
}  // namespace lambert
