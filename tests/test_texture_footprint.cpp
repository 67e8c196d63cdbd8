// The textured floor's reference (src/bench/accuracy_footprint.hpp) against what a test can state
// without it: the checker's measure along a row by a dense midpoint sum, a pixel's footprint
// average by dense point supersampling of the pixel (rays from the reference camera, the plane
// met here, the checker read with TexturedPlane::colour_at), and head-on views whose footprints
// are whole texels or whole checker periods, where the average is exactly 0, 1 or one half.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "bench/accuracy_footprint.hpp"
#include "bench/accuracy_scenes.hpp"
#include "math/reference_camera.hpp"

namespace lambert::bench {
namespace {

BenchScene bench_scene(const std::string& name) {
    for (const BenchScene& s : bench_scenes())
        if (s.name == name) return s;
    throw std::logic_error("no bench scene " + name);
}

// Share of colour 1 over [s0, s1] at row t by a midpoint sum of n points.
double row_share_by_sum(const TexturedPlane& p, double s0, double s1, double t, int n) {
    double sum = 0.0;
    for (int i = 0; i < n; ++i) sum += p.colour_at(s0 + (i + 0.5) / n * (s1 - s0), t);
    return sum / n;
}

// Deterministic jitter in [0, 1) (splitmix64 of the sample's number).
double jitter(uint64_t k) {
    uint64_t z = k * 0x9E3779B97F4A7C15ull + 0x94D049BB133111EBull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return double((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
}

// Share of colour 1 over pixel (px, py) by n x n point samples, one jittered in each cell of a
// regular grid (a regular grid alone aliases with the checker). Its error is random: about
// sqrt(E / (4 n^3)) for E square edges crossing the pixel, 3.6e-4 for E = 30 at n = 384.
double pixel_share_by_samples(const BenchScene& scene, Extent extent, uint32_t px, uint32_t py, int n) {
    const TexturedPlane& p = *scene.plane;
    double sum = 0.0;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const uint64_t sample = 2 * (uint64_t(j) * uint64_t(n) + uint64_t(i));
            const Ray r = reference_ray(scene.camera, extent, px + (i + jitter(sample)) / n, py + (j + jitter(sample + 1)) / n);
            const double d = -r.origin.y / r.direction.y;
            const double k = p.texels / p.tile;
            sum += p.colour_at((r.origin.x + d * r.direction.x) * k, (r.origin.z + d * r.direction.z) * k);
        }
    return sum / (double(n) * n);
}

TEST(TextureFootprint, RowShareIsTheCheckersMeasureAlongTheRow) {
    const TexturedPlane p = *bench_scene("floor-85").plane;  // squares of 4 texels
    ASSERT_EQ(p.square, 4u);
    // Whole squares and halves: exact.
    EXPECT_DOUBLE_EQ(row_share(p, 0.0, 4.0, 0.5), 0.0);
    EXPECT_DOUBLE_EQ(row_share(p, 4.0, 8.0, 0.5), 1.0);
    EXPECT_DOUBLE_EQ(row_share(p, 4.0, 8.0, 5.0), 0.0);  // an odd row inverts the row
    EXPECT_DOUBLE_EQ(row_share(p, 2.0, 6.0, 0.5), 0.5);
    EXPECT_DOUBLE_EQ(row_share(p, -4.0, 0.0, 0.5), 1.0);  // negative coordinates: floor, not truncation
    EXPECT_DOUBLE_EQ(row_share(p, -4.0, 0.0, -0.5), 0.0);
    EXPECT_DOUBLE_EQ(row_share(p, -17.0, 23.0, 3.0), 0.5);  // five whole periods
    // Arbitrary spans, against a midpoint sum of 200,000 points (error below 1e-5).
    const double spans[][3] = {{0.3, 1.1, 0.2}, {-7.25, 3.5, 9.9}, {13.1, 13.9, -2.2}, {-100.7, 57.3, -41.0}, {2.5, 9.75, 4.5}};
    for (const auto& s : spans) {
        const double want = row_share_by_sum(p, s[0], s[1], s[2], 200000);
        EXPECT_NEAR(row_share(p, s[0], s[1], s[2]), want, 2e-5) << s[0] << " " << s[1] << " " << s[2];
    }
}

TEST(TextureFootprint, PixelShareMatchesDenseSupersamplingAtGrazingAngles) {
    const Extent extent{256, 256};
    double worst = 0.0;
    for (const char* name : {"floor-60", "floor-80", "floor-85"}) {
        const BenchScene scene = bench_scene(name);
        for (uint32_t py : {0u, 3u, 40u, 127u, 200u, 255u})
            for (uint32_t px : {0u, 101u, 128u, 254u}) {
                const double exact = pixel_share(*scene.plane, scene.camera, extent, px, py);
                const double sampled = pixel_share_by_samples(scene, extent, px, py, 384);
                worst = std::max(worst, std::abs(exact - sampled));
                EXPECT_NEAR(exact, sampled, 2e-3) << name << " pixel " << px << "," << py;
                EXPECT_GE(exact, 0.0);
                EXPECT_LE(exact, 1.0);
            }
    }
    std::printf("[footprint] largest |exact - 384x384 samples| over 72 pixels: %.2e\n", worst);
}

TEST(TextureFootprint, HeadOnFootprintsOfWholeTexelsAndWholePeriodsAreExact) {
    const Extent extent{64, 64};
    // 1/2, 1 and 2 texels per pixel: a pixel lies inside one square, its share is that square's
    // colour. 8 texels per pixel: a pixel covers one whole period each way, half of each colour.
    for (double texels_per_pixel : {0.5, 1.0, 2.0, 8.0}) {
        const BenchScene scene = textured_floor("head-on", 0.0, 30.0, texels_per_pixel, extent.height);
        const TexturedPlane& p = *scene.plane;
        double worst = 0.0;
        for (uint32_t y = 0; y < extent.height; ++y)
            for (uint32_t x = 0; x < extent.width; ++x) {
                // The pixel centre's texel coordinates: the camera looks down, right = +x, up = -z.
                const double s = (x + 0.5 - 32.0) * texels_per_pixel, t = (y + 0.5 - 32.0) * texels_per_pixel;
                const double want = texels_per_pixel == 8.0 ? 0.5 : double(p.colour_at(s, t));
                worst = std::max(worst, std::abs(pixel_share(p, scene.camera, extent, x, y) - want));
            }
        std::printf("[footprint] head on, %.1f texels per pixel: largest error %.1e\n", texels_per_pixel, worst);
        EXPECT_LT(worst, 1e-9) << texels_per_pixel << " texels per pixel";
    }
}

TEST(TextureFootprint, RefusesViewsItCannotIntegrate) {
    BenchScene yawed = bench_scene("floor-60");
    yawed.camera.eye.x = 0.3;  // the right axis leaves the x axis: rows no longer have one depth
    EXPECT_THROW(make_floor_reference(yawed, {8, 8}), std::invalid_argument);
    EXPECT_THROW(textured_floor("horizon", 85.0, 12.0, 1.0, 256), std::invalid_argument);
    BenchScene spotlit = bench_scene("floor-60");
    spotlit.lighting.lights[0].type = LightType::Point;
    EXPECT_THROW(make_floor_reference(spotlit, {8, 8}), std::invalid_argument);
}

}  // namespace
}  // namespace lambert::bench
