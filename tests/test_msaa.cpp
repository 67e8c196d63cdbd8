// --msaa through the CLI (render, render --frames): each pixel of a 4x frame against an analytic
// ray cast of the same cube through the four sample points Vulkan's standard sample locations
// place in a pixel; unsupported counts are refused with exit 2, naming the device; a capture's
// frames are anti-aliased like single renders.
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

#include "image/png_io.hpp"
#include "math/raycast.hpp"
#include "math/reference_camera.hpp"
#include "support/cli.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;

// An emissive cube (no ambient, diffuse or specular term anywhere, so its colour is the emission
// exactly and flat) over a known background, turned so that its silhouette edges are slanted.
constexpr const char* kScene = R"({
  "lambert": 1,
  "camera": { "eye": [0, 0, 6], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 40 },
  "ambient": [0, 0, 0],
  "background": [0.1, 0.2, 0.3],
  "lights": [ { "direction": [0, 0, 1], "diffuse": [0, 0, 0], "specular": [0, 0, 0] } ],
  "nodes": [ { "mesh": "cube",
               "material": { "ambient": [0, 0, 0], "diffuse": [0, 0, 0], "emission": [0.9, 0.7, 0.1] },
               "transform": [ { "rotate": { "angle": 33, "axis": [1, 2, 0.5] } } ] } ]
})";
constexpr glm::dvec3 kBackground{0.1, 0.2, 0.3}, kColour{0.9, 0.7, 0.1};
constexpr Extent kSize{96, 72};

// The standard sample locations of the Vulkan specification ("Multisampling", table of standard
// sample locations) for 4 samples, in pixel units from the pixel's top-left corner.
constexpr std::array<glm::dvec2, 4> kStandard4{{{0.375, 0.125}, {0.875, 0.375}, {0.125, 0.625}, {0.625, 0.875}}};

Camera scene_camera() {
    Camera c;
    c.eye = {0, 0, 6};
    c.target = {0, 0, 0};
    c.up = {0, 1, 0};
    c.fov_y_degrees = 40;
    return c;
}

glm::dmat4 cube_model() { return glm::rotate(glm::dmat4(1.0), glm::radians(33.0), glm::normalize(glm::dvec3(1, 2, 0.5))); }

// Whether the ray through (x, y) hits the cube; nullopt when points 0.01 px around it disagree
// (the silhouette passes within rounding reach of the sample).
std::optional<bool> covered(double x, double y) {
    const Camera cam = scene_camera();
    const glm::dmat4 model = cube_model();
    const bool centre = intersect_box(reference_ray(cam, kSize, x, y), model).has_value();
    for (const glm::dvec2 d : {glm::dvec2(0.01, 0.01), glm::dvec2(-0.01, 0.01), glm::dvec2(0.01, -0.01), glm::dvec2(-0.01, -0.01)})
        if (intersect_box(reference_ray(cam, kSize, x + d.x, y + d.y), model).has_value() != centre) return std::nullopt;
    return centre;
}

class Msaa : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lambert-msaa-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
        std::ofstream(dir_ / "cube.json") << kScene;
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string scene() const { return (dir_ / "cube.json").string(); }
    fs::path dir_;
};

struct EdgeCheck {
    int compared = 0, partial = 0, worst = 0;
};

// Every pixel whose four sample points are clear of the silhouette against
// round(255 * (k/4 colour + (1 - k/4) background)), k the samples the cube covers.
EdgeCheck check_against_samples(const RgbaImage& img) {
    EdgeCheck r;
    for (uint32_t y = 0; y < kSize.height; ++y)
        for (uint32_t x = 0; x < kSize.width; ++x) {
            int k = 0;
            bool clear = true;
            for (const glm::dvec2 s : kStandard4) {
                const std::optional<bool> c = covered(x + s.x, y + s.y);
                if (!c) clear = false;
                else k += *c ? 1 : 0;
            }
            if (!clear) continue;
            ++r.compared;
            if (k != 0 && k != 4) ++r.partial;
            const glm::dvec3 expected = (k / 4.0) * kColour + (1.0 - k / 4.0) * kBackground;
            for (int c = 0; c < 3; ++c)
                r.worst = std::max(r.worst, std::abs(int(img.pixel(x, y)[c]) - int(std::lround(255.0 * expected[c]))));
        }
    return r;
}

TEST_F(Msaa, FourSamplesAverageTheCoverageOfTheStandardSamplePoints) {
    const fs::path out = dir_ / "4x.png";
    const auto r = test::run_lambert("render " + scene() + " --validation --msaa 4 --size 96x72 -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const EdgeCheck e = check_against_samples(read_png(out));
    EXPECT_GT(e.compared, 6000);
    EXPECT_GT(e.partial, 60) << "too few edge pixels to say anything about anti-aliasing";
    EXPECT_LE(e.worst, 1) << "over " << e.compared << " pixels, " << e.partial << " partly covered";
}

// The negative control: the same check fails a single-sampled frame (the edge pixels are all or
// nothing there), so the test above cannot pass without multisampling.
TEST_F(Msaa, OneSampleFailsTheCoverageCheck) {
    const fs::path out = dir_ / "1x.png";
    const auto r = test::run_lambert("render " + scene() + " --msaa 1 --size 96x72 -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_GT(check_against_samples(read_png(out)).worst, 40);
}

TEST_F(Msaa, CaptureFramesAreAntiAliasedLikeASingleRender) {
    const auto a = test::run_lambert("render " + scene() + " --validation --msaa 4 --frames 2 --size 96x72 -o " +
                                     (dir_ / "f.png").string());
    ASSERT_EQ(a.exit_code, 0) << a.output;
    const EdgeCheck e = check_against_samples(read_png(dir_ / "f-0000.png"));
    EXPECT_LE(e.worst, 1);
    EXPECT_GT(e.partial, 60);
}

TEST_F(Msaa, CountsOtherThanOneTwoFourEightAreUsageErrors) {
    for (const char* n : {"0", "3", "16", "x"}) {
        const fs::path out = dir_ / "bad.png";
        const auto r = test::run_lambert(std::string("render --msaa ") + n + " --size 8x8 -o " + out.string());
        EXPECT_EQ(r.exit_code, 2) << n << ": " << r.output;
        EXPECT_NE(r.output.find("--msaa"), std::string::npos) << r.output;
        EXPECT_FALSE(fs::exists(out));
    }
}

// lavapipe renders 1 and 4 samples only: 2 and 8 are refused before any pipeline is built,
// naming the device and what it supports. On a device that has them they render.
TEST_F(Msaa, CountsTheDeviceLacksAreRefusedNamingTheDevice) {
    for (const char* n : {"2", "8"}) {
        const fs::path out = dir_ / (std::string(n) + ".png");
        const auto r = test::run_lambert(std::string("render --msaa ") + n + " --size 8x8 -o " + out.string());
        if (r.exit_code == 0) {
            EXPECT_TRUE(fs::exists(out));
            continue;
        }
        EXPECT_EQ(r.exit_code, 2) << r.output;
        EXPECT_NE(r.output.find(std::string("--msaa ") + n + ": "), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("does not support " + std::string(n) + "x multisampling; it supports 1, "), std::string::npos)
            << r.output;
        EXPECT_FALSE(fs::exists(out));
    }
}

}  // namespace
}  // namespace lambert
