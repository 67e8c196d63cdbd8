// Depth precision on the GPU: two parallel squares facing the camera, the nearer red and the
// farther green, drawn in both orders; the nearer must win every pixel exactly where the CPU
// emulation (src/analysis/depth_precision.hpp, the full table in test_stability) says its float
// depth beats the farther one's. A representative subset of the table: reverse-Z resolving a
// relative gap of 1e-6 from the near plane out to 1e7 with an infinite far plane, the old
// conventional mapping losing gaps reverse-Z keeps, and the example of the issue that asked for
// reverse-Z (near 0.01, far 1e6, 0.5 units apart at 1,000).
#include <cstdio>
#include <iostream>
#include <limits>

#include <gtest/gtest.h>

#include "analysis/depth_precision.hpp"
#include "support/gpu_fixture.hpp"

namespace lambert {
namespace {

using analysis::depth_camera;
using analysis::depth_square;

constexpr Extent kExtent{16, 8};
constexpr double kInf = std::numeric_limits<double>::infinity();

// The two squares, the farther drawn first unless `nearer_first`.
Scene pair_scene(double z_near, double z_far, double distance, double gap, bool nearer_first) {
    Scene s;
    s.camera = depth_camera(z_near, z_far);
    s.background = {0.0, 0.0, 1.0};
    s.lighting.ambient = {1.0, 1.0, 1.0};  // no lights: the ambient variant, colour = material exactly
    Mesh square;
    square.name = "square";
    square.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    square.indices = {0, 1, 2, 0, 2, 3};  // counter-clockwise seen from +z, where the camera is
    s.meshes.push_back(square);
    Draw nearer, farther;
    nearer.model = depth_square(s.camera, kExtent.aspect(), distance);
    nearer.material = Material::colored({1.0, 0.0, 0.0});
    farther.model = depth_square(s.camera, kExtent.aspect(), distance * (1.0 + gap));
    farther.material = Material::colored({0.0, 1.0, 0.0});
    s.draws = nearer_first ? std::vector<Draw>{nearer, farther} : std::vector<Draw>{farther, nearer};
    return s;
}

struct Case {
    DepthMapping mapping;
    double z_near, z_far, distance, gap;
    bool expect_resolved;
};

class DepthPrecisionGpu : public test::GpuTest {
protected:
    // Red in every pixel, in both draw orders.
    bool nearer_wins(const Case& c) {
        for (bool nearer_first : {false, true}) {
            const RgbaImage img = render_with(pair_scene(c.z_near, c.z_far, c.distance, c.gap, nearer_first), kExtent,
                                              [&](Renderer& r) { r.set_depth_mapping(c.mapping); });
            for (uint32_t y = 0; y < img.height; ++y)
                for (uint32_t x = 0; x < img.width; ++x) {
                    const uint8_t* p = img.pixel(x, y);
                    if (!(p[0] == 255 && p[1] == 0 && p[2] == 0)) return false;
                }
        }
        return true;
    }
};

TEST_F(DepthPrecisionGpu, NearerSurfaceWinsWhereTheFloatDepthsSaySo) {
    constexpr DepthMapping R = DepthMapping::Reverse, C = DepthMapping::Conventional;
    const Case cases[] = {
        // The goal: reverse-Z, near 1e-2, no far plane, a relative gap of 1e-6 at every distance.
        {R, 1e-2, kInf, 1e-2, 1e-6, true},
        {R, 1e-2, kInf, 1.0, 1e-6, true},
        {R, 1e-2, kInf, 1e3, 1e-6, true},
        {R, 1e-2, kInf, 1e7, 1e-6, true},
        {R, 1e-3, kInf, 1e5, 1e-6, true},
        {R, 1.0, analysis::kDepthFiniteFar, 1e6, 1e-6, true},
        // The old mapping: fine close to the near plane, lost far from it.
        {C, 1e-2, analysis::kDepthFiniteFar, 1.0, 1e-3, true},
        {C, 1e-2, analysis::kDepthFiniteFar, 1e3, 1e-4, false},
        {C, 1e-2, kInf, 1e3, 1e-4, false},
        {C, 1e-2, analysis::kDepthFiniteFar, 1e7, 1e-2, false},  // both depths round to 1: nothing drawn
        // The example: near 0.01, far 1e6, 0.5 units apart at 1,000.
        {C, 1e-2, 1e6, 1e3, 5e-4, false},
        {R, 1e-2, 1e6, 1e3, 5e-4, true},
    };
    std::cout << "\n| mapping | near | far | distance | gap | nearer wins (GPU) | CPU emulation |\n|---|---:|---:|---:|---:|---|---|\n";
    for (const Case& c : cases) {
        const Camera cam = depth_camera(c.z_near, c.z_far);
        const bool cpu = analysis::resolves(c.mapping, cam, kExtent.aspect(), c.distance, c.gap);
        const bool gpu = nearer_wins(c);
        std::printf("| %s | %g | %g | %g | %g | %s | %s |\n", analysis::to_string(c.mapping), c.z_near, c.z_far,
                    c.distance, c.gap, gpu ? "yes" : "no", cpu ? "yes" : "no");
        std::fflush(stdout);
        SCOPED_TRACE(::testing::Message() << analysis::to_string(c.mapping) << " near " << c.z_near << " far " << c.z_far
                                          << " distance " << c.distance << " gap " << c.gap);
        EXPECT_EQ(cpu, c.expect_resolved) << "the CPU emulation";
        EXPECT_EQ(gpu, c.expect_resolved) << "the GPU";
    }
}

// The default mapping of the renderer is reverse-Z, and a pair the conventional mapping loses
// at this distance is kept: what every render, capture and viewer frame gets.
TEST_F(DepthPrecisionGpu, RendererDefaultsToReverseZ) {
    const Scene s = pair_scene(1e-2, kInf, 1e4, 1e-5, false);
    const RgbaImage img = render(s, kExtent);
    for (uint32_t y = 0; y < img.height; ++y)
        for (uint32_t x = 0; x < img.width; ++x) {
            const uint8_t* p = img.pixel(x, y);
            ASSERT_TRUE(p[0] == 255 && p[1] == 0 && p[2] == 0) << x << "," << y;
        }
}

// At equal depth the first draw keeps the pixel (GREATER, not GREATER_OR_EQUAL), as it did with
// LESS: scenes that draw a surface twice look as they did before reverse-Z.
TEST_F(DepthPrecisionGpu, EqualDepthKeepsTheFirstDraw) {
    for (DepthMapping m : {DepthMapping::Reverse, DepthMapping::Conventional})
        for (bool red_first : {true, false}) {
            SCOPED_TRACE(::testing::Message() << analysis::to_string(m) << (red_first ? ", red first" : ", green first"));
            const RgbaImage img = render_with(pair_scene(1e-2, kInf, 3.0, 0.0, red_first), kExtent,
                                              [&](Renderer& r) { r.set_depth_mapping(m); });
            for (uint32_t y = 0; y < img.height; ++y)
                for (uint32_t x = 0; x < img.width; ++x) {
                    const uint8_t* p = img.pixel(x, y);
                    ASSERT_EQ(p[0], red_first ? 255 : 0) << x << "," << y;
                    ASSERT_EQ(p[1], red_first ? 0 : 255) << x << "," << y;
                }
        }
}

// The near = 1e-2 rows of the table measured on the GPU: the smallest gap of kDepthGaps won in
// every pixel together with every larger one, next to the CPU emulation's. Reverse-Z must reach
// 1e-6 at every distance, finite and infinite far plane. The conventional columns are printed,
// not asserted: lavapipe's depth arithmetic separates some pairs that a plain float z / w
// rounds to the same depth (docs/numerics.md).
TEST_F(DepthPrecisionGpu, NearPlane1e2RowsOnTheGpu) {
    constexpr double n = 1e-2;
    const auto smallest = [&](DepthMapping m, double f, double z, bool on_gpu) {
        double won = std::numeric_limits<double>::quiet_NaN();
        for (double g : analysis::kDepthGaps) {
            const bool ok = on_gpu ? nearer_wins({m, n, f, z, g, false})
                                   : analysis::resolves(m, depth_camera(n, f), kExtent.aspect(), z, g);
            if (!ok) break;
            won = g;
        }
        return won;
    };
    std::cout << "\nnear 1e-2, smallest gap won on the GPU (CPU emulation)\n\n| distance | conventional, far 1e8 | "
                 "conventional, far inf | reverse-Z, far 1e8 | reverse-Z, far inf |\n|---:|---:|---:|---:|---:|\n";
    for (double z : analysis::kDepthDistances) {
        std::printf("| %.0e", z);
        for (DepthMapping m : {DepthMapping::Conventional, DepthMapping::Reverse})
            for (double f : {analysis::kDepthFiniteFar, kInf}) {
                const double gpu = smallest(m, f, z, true), cpu = smallest(m, f, z, false);
                std::printf(" | %.0e (%.0e)", gpu, cpu);
                if (m == DepthMapping::Reverse) {
                    EXPECT_LE(gpu, 1e-6) << "reverse-Z at distance " << z << ", far " << f;
                }
            }
        std::printf(" |\n");
    }
    std::fflush(stdout);
}

}  // namespace
}  // namespace lambert
