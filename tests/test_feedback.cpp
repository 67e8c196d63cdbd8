// What `render` says besides errors, through the CLI: the warning (and --fail-on-empty's exit 9)
// when a frame covers no pixel, with its cause; the default light of a scene without lights,
// placed relative to the camera, against the lighting formula; progress lines and whole output
// lines while a capture runs with stdout and stderr on pipes.
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "image/png_io.hpp"
#include "support/cli.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kObjEdge = fs::path(LAMBERT_SOURCE_DIR) / "assets/models/obj-edge";

class Feedback : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lambert-feedback-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string out(const std::string& name = "out.png") const { return (dir_ / name).string(); }
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(dir_ / name) << text;
        return (dir_ / name).string();
    }
    fs::path dir_;
};

// The four OBJ files of the test set that render as background only. In three the one
// triangle faces away from the fitted camera (its corners run clockwise seen from the front):
// the warning names that cause, --fail-on-empty exits 9 and still writes the image, and seen
// from the back they draw and nothing is said. The fourth's one face, 1 2 4, joins (0, 0, 0),
// (1, 2, 3) and (-1, -2, -3): three points on a line, drawn from no side.
TEST_F(Feedback, TheFourObjFilesThatRenderAsBackgroundAreReported) {
    const std::string head = "lambert: warning: the frame covers no pixel (the image is background only): its 1 triangle ";
    for (const char* name : {"leading-decimal-dot-issue-201.obj", "leading-zero-in-exponent-notation-issue-210.obj",
                             "multiple_spaces.obj"}) {
        const std::string model = (kObjEdge / name).string();
        const auto warned = test::run_lambert("render " + model + " --validation --size 192x108 -o " + out());
        EXPECT_EQ(warned.exit_code, 0) << name << ": " << warned.output;
        EXPECT_NE(warned.output.find(head + "faces away from the camera"), std::string::npos) << name << ": " << warned.output;
        fs::remove(out());
        const auto failed = test::run_lambert("render " + model + " --fail-on-empty --size 192x108 -o " + out());
        EXPECT_EQ(failed.exit_code, 9) << name << ": " << failed.output;
        EXPECT_TRUE(fs::exists(out())) << name << ": the image is written all the same";
        const auto back = test::run_lambert("render " + model + " --view back --fail-on-empty --size 192x108 -o " + out());
        EXPECT_EQ(back.exit_code, 0) << name << ": " << back.output;
        EXPECT_EQ(back.output, "") << name;
    }
    for (const char* view : {"front", "back", "top"}) {
        const auto r = test::run_lambert("render " + (kObjEdge / "number_formats.obj").string() + " --fail-on-empty --view " +
                                         view + " --size 192x108 -o " + out());
        EXPECT_EQ(r.exit_code, 9) << view << ": " << r.output;
        EXPECT_NE(r.output.find(head + "has no area (its corners lie on one line)"), std::string::npos) << r.output;
    }
}

TEST_F(Feedback, AModelOutsideTheViewIsReported) {
    const std::string box = std::string(LAMBERT_SOURCE_DIR) + "/assets/models/box/Box.gltf";
    const auto away = test::run_lambert("render " + box + " --camera-position 0,0,5 --camera-target 0,0,10 --fail-on-empty "
                                        "--size 96x54 -o " + out());
    EXPECT_EQ(away.exit_code, 9) << away.output;
    EXPECT_NE(away.output.find("all 12 triangles lie outside the view: the camera looks past the scene"), std::string::npos)
        << away.output;
    const auto plain = test::run_lambert("render " + box + " --fail-on-empty --size 96x54 -o " + out());
    EXPECT_EQ(plain.exit_code, 0) << plain.output;
    EXPECT_EQ(plain.output, "");
}

// A single-sided square facing +Z, turned about by a three-frame turntable: frame 0 sees its
// front, frames 1 and 2 (120 and 240 degrees) its back.
TEST_F(Feedback, EmptyFramesOfACaptureAreCountedAndTheFirstIsExplained) {
    const std::string scene = write("square.json", R"({"lambert": 1, "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
        "nodes": [ { "mesh": "plane", "transform": [ { "rotate": { "angle": 90, "axis": [1, 0, 0] } } ] } ]})");
    const auto r = test::run_lambert("render " + scene + " --frames 3 --fail-on-empty --size 64x48 -o " + out("f.png"));
    EXPECT_EQ(r.exit_code, 9) << r.output;
    EXPECT_NE(r.output.find("lambert: wrote 3 frames, " + out("f-0000.png") + " to " + out("f-0002.png") + ", in "),
              std::string::npos) << r.output;
    EXPECT_NE(r.output.find(", 2 of them empty\n"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("warning: frame 1 (the first of 2) covers no pixel (the image is background only): all 2 "
                            "triangles face away from the camera"),
              std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(out("f-0002.png")));
}

int max_difference(const RgbaImage& a, const RgbaImage& b) {
    if (a.width != b.width || a.height != b.height) return 1 << 20;
    int worst = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) worst = std::max(worst, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
    return worst;
}

// spot.obj has no normals and no `s` line: flat by default; --smooth-angle 180 draws what one
// smoothing group over the whole file draws (a copy with "s 1" in front).
TEST_F(Feedback, ObjNormalOptionsThroughTheCli) {
    const fs::path spot = fs::path(LAMBERT_SOURCE_DIR) / "assets/models/spot-obj/spot.obj";
    std::ifstream in(spot);
    std::ofstream(dir_ / "spot-s1.obj") << "s 1\n" << in.rdbuf();
    const std::string size = " --validation --size 160x90 -o ";
    ASSERT_EQ(test::run_lambert("render " + spot.string() + size + out("flat.png")).exit_code, 0);
    ASSERT_EQ(test::run_lambert("render " + spot.string() + " --smooth-angle 180" + size + out("smooth.png")).exit_code, 0);
    ASSERT_EQ(test::run_lambert("render " + (dir_ / "spot-s1.obj").string() + size + out("group.png")).exit_code, 0);
    EXPECT_LE(max_difference(read_png(out("smooth.png")), read_png(out("group.png"))), 1);
    EXPECT_GT(max_difference(read_png(out("flat.png")), read_png(out("smooth.png"))), 10) << "the default is not flat";
    const auto both = test::run_lambert("render " + spot.string() + " --flat-normals --smooth-angle 30 -o " + out("x.png"));
    EXPECT_EQ(both.exit_code, 2) << both.output;
    EXPECT_NE(both.output.find("excludes"), std::string::npos) << both.output;
    const auto wide = test::run_lambert("render " + spot.string() + " --smooth-angle 200 -o " + out("x.png"));
    EXPECT_EQ(wide.exit_code, 2) << wide.output;
    EXPECT_NE(wide.output.find("--smooth-angle: 200 is outside 0 to 180"), std::string::npos) << wide.output;
    EXPECT_FALSE(fs::exists(out("x.png")));
}

json explained_light(const std::string& output, glm::dvec3& eye, glm::dvec3& target, glm::dvec3& up) {
    const auto line = [&](const std::string& head) {
        const std::size_t at = output.find("\n" + head);
        if (at == std::string::npos) return json();
        const std::size_t from = at + 1 + head.size();
        std::string text = output.substr(from, output.find('\n', from) - from);
        return json::parse(text.substr(0, text.rfind('}') + 1));
    };
    const json cam = line("camera: ");
    const auto vec = [](const json& j) { return glm::dvec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()); };
    if (cam.is_null()) return json();
    eye = vec(cam["eye"]);
    target = vec(cam["target"]);
    up = vec(cam["up"]);
    return line("light: ");
}

// The light's direction in the camera's own axes (right, up, back), computed here.
glm::dvec3 in_camera(const glm::dvec3& towards, const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up) {
    const glm::dvec3 back = glm::normalize(eye - target), right = glm::normalize(glm::cross(up, back));
    const glm::dvec3 u = glm::cross(back, right), l = glm::normalize(towards);
    return {glm::dot(l, right), glm::dot(l, u), glm::dot(l, back)};
}

// A bare model's light, (-0.4, 0.7, 0.6) for its default view from (0.3, 0.35, 1): that place
// relative to the camera is what a scene file without lights and --view back get too.
TEST_F(Feedback, ScenesWithoutLightsGetTheDefaultLightPlacedForTheirCamera) {
    const glm::dvec3 expected = in_camera({-0.4, 0.7, 0.6}, {0.3, 0.35, 1.0}, {0, 0, 0}, {0, 1, 0});
    const std::string square = R"({"lambert": 1, "camera": {"eye": [1, 2, 6], "target": [0, 0, 0]}, "ambient": [0.1, 0.1, 0.1],
        "nodes": [ { "mesh": "plane", "color": [0.8, 0.6, 0.4], "transform": [ { "rotate": { "angle": 90, "axis": [1, 0, 0] } } ] } ]})";
    const auto r = test::run_lambert("render " + write("square.json", square) + " --explain --size 64x48 -o " + out());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    glm::dvec3 eye, target, up;
    const json light = explained_light(r.output, eye, target, up);
    ASSERT_TRUE(light.is_object()) << r.output;
    const glm::dvec3 l(light["direction"][0].get<double>(), light["direction"][1].get<double>(), light["direction"][2].get<double>());
    EXPECT_LT(glm::length(in_camera(l, eye, target, up) - expected), 1e-12);
    EXPECT_EQ(light["diffuse"], json({0.85, 0.85, 0.85}));
    // The square faces +Z: its centre pixel is colour * (ambient + 0.85 max(n.l, 0)), n = +Z,
    // rounded from double (the square has no specular colour).
    const RgbaImage img = read_png(out());
    const double diffuse = 0.85 * std::max(glm::normalize(l).z, 0.0);
    const double colour[3] = {0.8, 0.6, 0.4};
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(img.pixel(32, 24)[c], std::round(255.0 * std::min(1.0, colour[c] * (0.1 + diffuse))), 1) << c;

    // "lights": [] asks for none: ambient only.
    const std::string dark = square.substr(0, square.rfind('}')) + R"(, "lights": []})";
    const auto d = test::run_lambert("render " + write("dark.json", dark) + " --explain --size 64x48 -o " + out("dark.png"));
    ASSERT_EQ(d.exit_code, 0) << d.output;
    EXPECT_EQ(d.output.find("\nlight: "), std::string::npos) << d.output;
    EXPECT_NE(d.output.find("variant: ambient"), std::string::npos) << d.output;
    EXPECT_EQ(read_png(out("dark.png")).pixel(32, 24)[0], std::lround(255.0 * 0.8 * 0.1));

    // A bare model seen from the back keeps the light in the same place relative to the camera.
    const auto b = test::run_lambert("render " + std::string(LAMBERT_SOURCE_DIR) +
                                     "/assets/models/box/Box.gltf --view back --explain --size 64x48 -o " + out("b.png"));
    ASSERT_EQ(b.exit_code, 0) << b.output;
    const json back = explained_light(b.output, eye, target, up);
    ASSERT_TRUE(back.is_object()) << b.output;
    const glm::dvec3 lb(back["direction"][0].get<double>(), back["direction"][1].get<double>(), back["direction"][2].get<double>());
    EXPECT_LT(glm::length(in_camera(lb, eye, target, up) - expected), 1e-12);
}

// With stdout and stderr on pipes, each line arrives as soon as it is printed, before the
// capture ends: the first stdout line (--explain) and the first progress line are read while
// the last frame is not written yet. Then the 100 % line and the summary.
TEST_F(Feedback, ProgressAndOutputLinesArriveWhileACaptureRunsOnPipes) {
    for (const bool on_stderr : {false, true}) {
        const std::string last = out("p-0039.png");
        fs::remove(last);
        const std::string cmd = std::string(LAMBERT_BINARY) + " render --explain --frames 40 --size 640x360 -o " + out("p.png") +
                                (on_stderr ? " 2>&1 >/dev/null" : " 2>/dev/null");
        FILE* p = popen(cmd.c_str(), "r");
        ASSERT_NE(p, nullptr);
        char line[4096];
        ASSERT_NE(std::fgets(line, sizeof line, p), nullptr);
        const bool early = !fs::exists(last);
        std::string rest = line;
        while (std::fgets(line, sizeof line, p)) rest += line;
        EXPECT_EQ(pclose(p), 0) << rest;
        EXPECT_TRUE(early) << (on_stderr ? "stderr" : "stdout") << " held its first line until the end:\n" << rest;
        if (on_stderr) {
            EXPECT_EQ(rest.rfind("lambert: 10% (4 of 40 frames)\n", 0), 0u) << rest;
            EXPECT_NE(rest.find("lambert: 100% (40 of 40 frames)\nlambert: wrote 40 frames, "), std::string::npos) << rest;
            EXPECT_EQ(std::count(rest.begin(), rest.end(), '\n'), 11) << rest;  // ten tenths and the summary
        } else {
            EXPECT_EQ(rest.rfind("device: ", 0), 0u) << rest;
        }
    }
}

}  // namespace
}  // namespace lambert
