// The library API (src/lambert/lambert.hpp) in the build tree, with the validation layer on: its
// frames are the pixels `lambert render` writes, a turntable starts at the plain frame, and each
// failure comes as the documented ErrorKind. (tests/consumer/ uses the same API from an installed
// package.)
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "image/png_io.hpp"
#include "lambert/lambert.hpp"

namespace {

namespace fs = std::filesystem;

lambert::HeadlessOptions validated() {
    lambert::HeadlessOptions o;
    o.validation = true;
    return o;
}

// The ErrorKind `f` throws; fails the test when it throws nothing.
template <class F>
lambert::ErrorKind kind_thrown(F&& f) {
    try {
        f();
    } catch (const lambert::Error& e) {
        return e.kind();
    }
    ADD_FAILURE() << "no lambert::Error thrown";
    return lambert::ErrorKind::internal;
}

TEST(Headless, FrameIsThePngOfLambertRender) {
    lambert::Headless gpu(validated());
    EXPECT_FALSE(gpu.device_name().empty());
    gpu.load_scene("default", 96, 54);
    const lambert::Image image = gpu.render();
    ASSERT_EQ(image.width, 96u);
    ASSERT_EQ(image.height, 54u);
    ASSERT_EQ(image.rgba.size(), 96u * 54u * 4u);

    const fs::path png = fs::temp_directory_path() / ("lambert-headless-" + std::to_string(::getpid()) + ".png");
    const std::string cmd = std::string(LAMBERT_BINARY) + " render default --size 96x54 -o " + png.string();
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const lambert::RgbaImage cli = lambert::read_png(png);
    fs::remove(png);
    EXPECT_TRUE(cli.pixels == image.rgba) << "the library's frame differs from the CLI's PNG";
    EXPECT_EQ(image.pixel(95, 53)[3], 255);
    EXPECT_EQ(gpu.validation_messages(), 0u);
}

TEST(Headless, TurntableStartsAtTheFrameAndTurns) {
    lambert::Headless gpu(validated());
    gpu.load_scene(std::string(LAMBERT_SOURCE_DIR) + "/assets/models/box/Box.glb", 48, 48);
    const lambert::Image still = gpu.render();
    std::vector<lambert::Image> frames;
    std::vector<uint32_t> order;
    gpu.render_turntable(4, 90.0, [&](uint32_t k, const lambert::Image& f) {
        order.push_back(k);
        frames.push_back(f);
    });
    ASSERT_EQ(order, (std::vector<uint32_t>{0, 1, 2, 3}));
    EXPECT_TRUE(frames[0].rgba == still.rgba);
    EXPECT_FALSE(frames[1].rgba == still.rgba) << "a turned box looks different";
    EXPECT_EQ(gpu.validation_messages(), 0u);
}

TEST(Headless, FailuresAreErrorKinds) {
    lambert::Headless gpu(validated());
    EXPECT_EQ(kind_thrown([&] { gpu.render(); }), lambert::ErrorKind::usage);  // nothing loaded
    EXPECT_EQ(kind_thrown([&] { gpu.load_scene("default", 0, 10); }), lambert::ErrorKind::usage);
    EXPECT_EQ(kind_thrown([&] { gpu.load_scene("default", 1u << 20, 10); }), lambert::ErrorKind::usage);
    EXPECT_EQ(kind_thrown([&] { gpu.load_scene("/nonexistent/scene.json", 8, 8); }), lambert::ErrorKind::input);
    gpu.load_scene("clear", 8, 8);
    EXPECT_EQ(gpu.render().width, 8u);
    EXPECT_EQ(kind_thrown([&] { gpu.load_scene("no-such-built-in", 8, 8); }), lambert::ErrorKind::input);
    EXPECT_EQ(kind_thrown([&] { gpu.render(); }), lambert::ErrorKind::usage);  // the failed load unloaded
    lambert::HeadlessOptions none;
    none.device = "no device has this name";
    EXPECT_EQ(kind_thrown([&] { lambert::Headless other(none); }), lambert::ErrorKind::no_device);
    EXPECT_EQ(gpu.validation_messages(), 0u);
}

TEST(Headless, VersionIsTheProjectVersion) {
    const std::string v = lambert::version();
    EXPECT_EQ(v.find_first_not_of("0123456789."), std::string::npos) << v;
    EXPECT_EQ(std::count(v.begin(), v.end(), '.'), 2) << v;
}

}  // namespace
