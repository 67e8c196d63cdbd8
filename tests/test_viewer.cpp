// The viewer under Xvfb (ctest starts it through xvfb-run): scripted runs of `lambert view`
// with the validation layer on; any validation message makes the viewer exit non-zero.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "image/png_io.hpp"
#include "support/cli.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;

using Result = test::CliResult;
Result run(const std::string& args) { return test::run_lambert(args); }

int max_difference(const RgbaImage& a, const RgbaImage& b) {
    if (a.width != b.width || a.height != b.height) return 1 << 20;
    int worst = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) worst = std::max(worst, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
    return worst;
}

class Viewer : public ::testing::Test {
protected:
    void SetUp() override {
        if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY: run through xvfb-run (ctest does)";
        dir_ = fs::temp_directory_path() / ("lambert-view-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(Viewer, ScreenshotMatchesHeadlessRender) {
    const Result v = run("view --validation --frames 5 --size 400x300 --screenshot " + (dir_ / "view.png").string());
    ASSERT_EQ(v.exit_code, 0) << v.output;
    const Result r = run("render --validation --size 400x300 -o " + (dir_ / "render.png").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_LE(max_difference(read_png(dir_ / "view.png"), read_png(dir_ / "render.png")), 1);
}

TEST_F(Viewer, SceneFileScreenshotMatchesHeadlessRender) {
    const std::string scene = std::string(LAMBERT_SOURCE_DIR) + "/assets/scenes/shapes.json";
    const Result v = run("view " + scene + " --validation --frames 3 --size 320x240 --screenshot " + (dir_ / "v.png").string());
    ASSERT_EQ(v.exit_code, 0) << v.output;
    const Result r = run("render " + scene + " --validation --size 320x240 -o " + (dir_ / "r.png").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_LE(max_difference(read_png(dir_ / "v.png"), read_png(dir_ / "r.png")), 1);
}

// --msaa reaches the viewer's frame images: its screenshot equals the anti-aliased render, which
// differs from the single-sampled one along every edge.
TEST_F(Viewer, MsaaScreenshotMatchesHeadlessMsaaRender) {
    const Result v = run("view --validation --msaa 4 --frames 3 --size 320x240 --screenshot " + (dir_ / "v.png").string());
    ASSERT_EQ(v.exit_code, 0) << v.output;
    const Result r = run("render --validation --msaa 4 --size 320x240 -o " + (dir_ / "r4.png").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Result r1 = run("render --size 320x240 -o " + (dir_ / "r1.png").string());
    ASSERT_EQ(r1.exit_code, 0) << r1.output;
    EXPECT_LE(max_difference(read_png(dir_ / "v.png"), read_png(dir_ / "r4.png")), 1);
    EXPECT_GT(max_difference(read_png(dir_ / "v.png"), read_png(dir_ / "r1.png")), 20);
}

// --lod-error reaches the viewer: its first frame is the simplified one `render` draws with the
// same bound at the same size (which differs from the exact frame), and a bad value is exit 2.
TEST_F(Viewer, LodErrorGivesTheHeadlessLodRender) {
    const std::string scene = std::string(LAMBERT_SOURCE_DIR) + "/assets/models/metal-rough-spheres-notex/MetalRoughSpheresNoTextures.glb";
    const Result v = run("view " + scene + " --lod-error 2 --validation --frames 3 --size 320x240 --screenshot " + (dir_ / "v.png").string());
    ASSERT_EQ(v.exit_code, 0) << v.output;
    EXPECT_NE(v.output.find("level of detail (--lod-error 2 px"), std::string::npos) << v.output;
    const Result r = run("render " + scene + " --lod-error 2 --size 320x240 -o " + (dir_ / "r.png").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Result plain = run("render " + scene + " --size 320x240 -o " + (dir_ / "plain.png").string());
    ASSERT_EQ(plain.exit_code, 0) << plain.output;
    EXPECT_LE(max_difference(read_png(dir_ / "v.png"), read_png(dir_ / "r.png")), 1);
    EXPECT_GT(max_difference(read_png(dir_ / "r.png"), read_png(dir_ / "plain.png")), 20);
    const Result bad = run("view --lod-error -1 --frames 1");
    EXPECT_EQ(bad.exit_code, 2) << bad.output;
    EXPECT_NE(bad.output.find("--lod-error: -1 is outside 0 to 10000"), std::string::npos) << bad.output;
}

// The camera options reach the viewer: its first frame is the camera `render` uses.
TEST_F(Viewer, CameraOptionsGiveTheHeadlessRendersCamera) {
    const std::string scene = std::string(LAMBERT_SOURCE_DIR) + "/assets/scenes/shapes.json";
    const std::string camera = " --view left --azimuth 25 --elevation 15 --fov 50";
    const Result v = run("view " + scene + camera + " --validation --frames 3 --size 320x240 --screenshot " + (dir_ / "v.png").string());
    ASSERT_EQ(v.exit_code, 0) << v.output;
    const Result r = run("render " + scene + camera + " --size 320x240 -o " + (dir_ / "r.png").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Result plain = run("render " + scene + " --size 320x240 -o " + (dir_ / "plain.png").string());
    ASSERT_EQ(plain.exit_code, 0) << plain.output;
    EXPECT_LE(max_difference(read_png(dir_ / "v.png"), read_png(dir_ / "r.png")), 1);
    EXPECT_GT(max_difference(read_png(dir_ / "v.png"), read_png(dir_ / "plain.png")), 20);
}

TEST_F(Viewer, HundredResizeMinimizeRestoreCyclesWithoutMessages) {
    const Result v = run("view --validation --frames 10 --resize-cycles 100 --size 480x320");
    EXPECT_EQ(v.exit_code, 0) << v.output;
    EXPECT_EQ(v.output.find("validation"), std::string::npos) << v.output;
}

// A copy of shaders/ whose lit.frag has an error on a known line: reload must report that line
// and keep drawing with the last good pipeline (the screenshot still equals the headless render).
TEST_F(Viewer, BrokenShaderReloadKeepsTheLastGoodPipeline) {
    const fs::path shaders = dir_ / "shaders";
    fs::copy(fs::path(LAMBERT_SOURCE_DIR) / "shaders", shaders);
    {
        std::ofstream f(shaders / "lit.frag", std::ios::app);
        f << "this is not GLSL;\n";
    }
    std::ifstream in(shaders / "lit.frag");
    int lines = 0;
    for (std::string l; std::getline(in, l);) ++lines;
    const Result v = run("view --validation --frames 6 --reload-after 2 --size 320x240 --shader-dir " + shaders.string() +
                         " --screenshot " + (dir_ / "v.png").string());
    ASSERT_EQ(v.exit_code, 0) << v.output;
    EXPECT_NE(v.output.find("lit.frag:" + std::to_string(lines) + ":"), std::string::npos) << v.output;
    EXPECT_NE(v.output.find("last good pipeline"), std::string::npos) << v.output;
    const Result r = run("render --size 320x240 -o " + (dir_ / "r.png").string());
    ASSERT_EQ(r.exit_code, 0);
    EXPECT_LE(max_difference(read_png(dir_ / "v.png"), read_png(dir_ / "r.png")), 1);
}

// A working edit is picked up: the fragment shader halves its output, and so does the picture.
TEST_F(Viewer, ShaderReloadUsesTheEditedShader) {
    const fs::path shaders = dir_ / "shaders";
    fs::copy(fs::path(LAMBERT_SOURCE_DIR) / "shaders", shaders);
    std::ifstream in(shaders / "lit.frag");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string from = "out_color = vec4(c, 1.0);";
    ASSERT_NE(text.find(from), std::string::npos);
    text.replace(text.find(from), from.size(), "out_color = vec4(0.5 * c, 1.0);");
    std::ofstream(shaders / "lit.frag") << text;
    const Result v = run("view --validation --frames 4 --reload-after 1 --size 160x120 --shader-dir " + shaders.string() +
                         " --screenshot " + (dir_ / "v.png").string());
    ASSERT_EQ(v.exit_code, 0) << v.output;
    EXPECT_NE(v.output.find("reloaded shaders"), std::string::npos) << v.output;
    ASSERT_EQ(run("render --size 160x120 -o " + (dir_ / "r.png").string()).exit_code, 0);
    const RgbaImage a = read_png(dir_ / "v.png"), b = read_png(dir_ / "r.png");
    int checked = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4)
        if (b.pixels[i] > 100) {  // bright enough that halving is unambiguous
            EXPECT_NEAR(a.pixels[i], b.pixels[i] / 2.0, 1.0) << "pixel " << i / 4;
            ++checked;
        }
    EXPECT_GT(checked, 100);
}

TEST_F(Viewer, BrokenSceneReloadKeepsTheLastGoodScene) {
    const fs::path scene = dir_ / "scene.json";
    std::ofstream(scene) << R"({ "nodes": [ { "mesh": "cube", "color": [0.9, 0.2, 0.2] } ], "lights": [ { "direction": [0, 0, 1] } ] })";
    // The viewer prints its key help once the scene is loaded; then the file breaks, and the
    // scripted reload 40 frames later must report the error and keep the last good scene.
    const std::string cmd = std::string(LAMBERT_BINARY) + " view " + scene.string() +
                            " --validation --frames 60 --reload-after 40 --size 160x120 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    ASSERT_NE(p, nullptr);
    std::string out;
    char line[4096];
    bool broke = false;
    while (fgets(line, sizeof line, p)) {
        out += line;
        if (!broke && out.find("Esc: quit") != std::string::npos) {
            std::ofstream(scene) << R"({ "nodes": [ { "mesh": "cube", "colour": [0.9, 0.2, 0.2] } ] })";
            broke = true;
        }
    }
    const int status = pclose(p);
    EXPECT_TRUE(broke) << out;
    EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 0) << out;
    EXPECT_NE(out.find("kept the last good scene"), std::string::npos) << out;
    EXPECT_NE(out.find("nodes[0]: unknown key \"colour\""), std::string::npos) << out;

    // Starting on a broken file is an input error, as for render.
    const Result broken = run("view " + scene.string() + " --frames 2 --size 160x120");
    EXPECT_EQ(broken.exit_code, 3) << broken.output;
}

}  // namespace
}  // namespace lambert
