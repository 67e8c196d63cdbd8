// The built-in scene through the real command line: `lambert render -o FILE --size WxH`.
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "image/png_io.hpp"

namespace lambert {
namespace {

std::filesystem::path temp_dir() {
    auto dir = std::filesystem::temp_directory_path() / ("lambert-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir;
}

TEST(DefaultScene, RendersDecodesHasTheSizeAndIsNotUniform) {
    const auto out = temp_dir() / "default.png";
    const std::string cmd = std::string(LAMBERT_BINARY) + " render --validation -o " + out.string() + " --size 320x200";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const RgbaImage img = read_png(out);
    EXPECT_EQ(img.width, 320u);
    EXPECT_EQ(img.height, 200u);
    std::set<uint32_t> colours;
    for (std::size_t i = 0; i < img.pixels.size(); i += 4)
        colours.insert(uint32_t(img.pixels[i]) << 16 | uint32_t(img.pixels[i + 1]) << 8 | img.pixels[i + 2]);
    EXPECT_GT(colours.size(), 50u) << "a lit scene has many shades";
    std::filesystem::remove_all(out.parent_path());
}

}  // namespace
}  // namespace lambert
