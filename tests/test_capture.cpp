// Multi-frame capture through the CLI: numbered files, frame 0 equal to a single render, the
// turntable actually turning, and byte-identical output for the same command.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "image/png_io.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;

std::string bytes(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

int run(const std::string& args) {
    const std::string cmd = std::string(LAMBERT_BINARY) + " " + args;
    return std::system(cmd.c_str());
}

class CaptureCli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lambert-capture-" + std::to_string(::getpid()));
        fs::create_directories(dir_ / "a");
        fs::create_directories(dir_ / "b");
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(CaptureCli, TurntableFramesAreDeterministicAndStartAtTheSceneCamera) {
    const std::string common = " --validation --frames 6 --size 160x120";
    ASSERT_EQ(run("render" + common + " -o " + (dir_ / "a" / "f.png").string()), 0);
    ASSERT_EQ(run("render" + common + " -o " + (dir_ / "b" / "f.png").string()), 0);
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_ / "a")) ++files;
    EXPECT_EQ(files, 6u);
    for (int k = 0; k < 6; ++k) {
        const std::string name = "f-000" + std::to_string(k) + ".png";
        EXPECT_EQ(bytes(dir_ / "a" / name), bytes(dir_ / "b" / name)) << name << " differs between two runs";
    }
    ASSERT_EQ(run("render --size 160x120 -o " + (dir_ / "single.png").string()), 0);
    EXPECT_EQ(read_png(dir_ / "a" / "f-0000.png").pixels, read_png(dir_ / "single.png").pixels);
    EXPECT_NE(read_png(dir_ / "a" / "f-0001.png").pixels, read_png(dir_ / "a" / "f-0000.png").pixels)
        << "the camera turns between frames";
}

// The template rule (render/output_name.hpp) names the same frames as the original rule, and a
// single frame through a template is the single render.
TEST_F(CaptureCli, TemplateNamesHoldTheSameFrames) {
    const std::string common = " --frames 3 --size 64x36";
    ASSERT_EQ(run("render" + common + " -o " + (dir_ / "a" / "out.png").string()), 0);
    ASSERT_EQ(run("render" + common + " -o '" + (dir_ / "b" / "t-{frame:03}.png").string() + "'"), 0);
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_ / "b")) ++files;
    EXPECT_EQ(files, 3u);
    for (int k = 0; k < 3; ++k) {
        const std::string a = "out-000" + std::to_string(k) + ".png", b = "t-00" + std::to_string(k) + ".png";
        ASSERT_TRUE(fs::exists(dir_ / "b" / b)) << b;
        EXPECT_EQ(bytes(dir_ / "a" / a), bytes(dir_ / "b" / b)) << a << " vs " << b;
    }
    ASSERT_EQ(run("render --size 64x36 -o '" + (dir_ / "one-{model}-{frame:02}.png").string() + "'"), 0);
    ASSERT_TRUE(fs::exists(dir_ / "one-default-00.png"));
    EXPECT_EQ(bytes(dir_ / "one-default-00.png"), bytes(dir_ / "a" / "out-0000.png"));
}

TEST_F(CaptureCli, SingleRendersAreDeterministic) {
    for (const std::string& scene : {std::string("default"), std::string(LAMBERT_SOURCE_DIR) + "/assets/scenes/shapes.json"}) {
        ASSERT_EQ(run("render " + scene + " --size 200x150 -o " + (dir_ / "a" / "x.png").string()), 0);
        ASSERT_EQ(run("render " + scene + " --size 200x150 -o " + (dir_ / "b" / "x.png").string()), 0);
        EXPECT_EQ(bytes(dir_ / "a" / "x.png"), bytes(dir_ / "b" / "x.png")) << scene;
    }
}

}  // namespace
}  // namespace lambert
