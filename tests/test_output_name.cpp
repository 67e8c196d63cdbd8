// The output-name rule (render/output_name.hpp, docs/cli.md#output-names): templates with
// {frame}, {frame:0W} and {model}, the original rule for a pattern without braces, and the
// refusals, in the library and through the CLI (exit 2 before any device is opened, no file).
// Expected names are written out by hand from the documented rule.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "render/output_name.hpp"
#include "support/cli.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;

TEST(OutputName, PatternWithoutBracesKeepsTheOriginalRule) {
    EXPECT_EQ(OutputName("out/f.png").path(7, 120), fs::path("out/f-0007.png"));
    EXPECT_EQ(OutputName("f").path(3, 10), fs::path("f-0003.png"));                 // no extension: .png
    EXPECT_EQ(OutputName("f.png").path(12345, 20000), fs::path("f-12345.png"));     // digits of N - 1
    EXPECT_EQ(OutputName("f.png").path(5, 100000), fs::path("f-00005.png"));
    EXPECT_EQ(OutputName("f.png").path(5, 10000), fs::path("f-0005.png"));          // 9999 has four digits
    EXPECT_EQ(OutputName("f.png").path(0, 10001), fs::path("f-00000.png"));         // 10000 has five
    EXPECT_EQ(OutputName("dir/single.png").path(0, 1), fs::path("dir/single.png"));  // one frame: as given
    EXPECT_EQ(OutputName("noext").path(0, 1), fs::path("noext"));
    EXPECT_FALSE(OutputName("out.png").templated());
}

TEST(OutputName, FrameFieldIsTheAbsoluteFrameNumber) {
    const OutputName name("turn-{frame:04}.png");
    EXPECT_TRUE(name.templated());
    EXPECT_TRUE(name.has_frame());
    EXPECT_FALSE(name.has_model());
    EXPECT_EQ(name.path(0, 24), fs::path("turn-0000.png"));
    EXPECT_EQ(name.path(17, 24), fs::path("turn-0017.png"));
    EXPECT_EQ(name.path(12345, 20000), fs::path("turn-12345.png"));  // the width is a minimum
    EXPECT_EQ(name.path(0, 1), fs::path("turn-0000.png"));           // the same rule for one frame
    EXPECT_EQ(OutputName("f{frame}.png").path(7, 120), fs::path("f7.png"));
    EXPECT_EQ(OutputName("f{frame:01}.png").path(42, 120), fs::path("f42.png"));
    EXPECT_EQ(OutputName("f{frame:09}").path(42, 120), fs::path("f000000042"));  // no extension added
    EXPECT_EQ(OutputName("{frame:03}/{frame}.png").path(5, 9), fs::path("005/5.png"));
}

TEST(OutputName, ModelFieldIsTheInputStem) {
    const OutputName name("thumbs/{model}-{frame:02}.png");
    EXPECT_TRUE(name.has_model());
    EXPECT_EQ(name.path(3, 8, "Suzanne"), fs::path("thumbs/Suzanne-03.png"));
    EXPECT_EQ(OutputName("{model}.png").path(0, 1, "Box"), fs::path("Box.png"));
    EXPECT_EQ(model_stem("assets/models/suzanne/Suzanne.gltf"), "Suzanne");
    EXPECT_EQ(model_stem("scenes/a.b.json"), "a.b");
    EXPECT_EQ(model_stem("default"), "default");
}

TEST(OutputName, DoubledBracesAreLiteral) {
    const OutputName name("a{{b}}-{frame}.png");
    EXPECT_EQ(name.path(2, 3), fs::path("a{b}-2.png"));
    EXPECT_EQ(OutputName("{{}}.png").path(0, 1), fs::path("{}.png"));
    EXPECT_TRUE(OutputName("{{}}.png").templated());  // a brace makes it a template: no -0000 suffix
}

void expect_refused(const std::string& pattern, const std::string& fragment) {
    try {
        OutputName name(pattern);
        FAIL() << pattern << " was accepted";
    } catch (const OutputNameError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(pattern), std::string::npos) << "names the template: " << e.what();
    }
}

TEST(OutputName, BadTemplatesAreRefusedWithTheReason) {
    expect_refused("f-{frme}.png", "unknown field '{frme}'");
    expect_refused("f-{}.png", "unknown field '{}'");
    expect_refused("f-{Frame}.png", "unknown field '{Frame}'");
    expect_refused("f-{frame.png", "'{' at byte 2 is not closed");
    expect_refused("f-{frame{model}}.png", "'{' at byte 2 is not closed");
    expect_refused("f-frame}.png", "'}' at byte 7 closes no field");
    expect_refused("f-{frame:4}.png", "0 and a width from 1 to 9");
    expect_refused("f-{frame:00}.png", "0 and a width from 1 to 9");
    expect_refused("f-{frame:010}.png", "0 and a width from 1 to 9");
    expect_refused("f-{frame:}.png", "0 and a width from 1 to 9");
    expect_refused("f-{model:04}.png", "{model} takes no format");
}

TEST(OutputName, SeveralFramesNeedTheFrameField) {
    EXPECT_NO_THROW(OutputName("out.png").check_frames(24));         // the original rule numbers them
    EXPECT_NO_THROW(OutputName("f-{frame}.png").check_frames(24));
    EXPECT_NO_THROW(OutputName("{model}.png").check_frames(1));
    EXPECT_THROW(OutputName("{model}.png").check_frames(2), OutputNameError);
    EXPECT_THROW(OutputName("a{{b}}.png").check_frames(24), OutputNameError);
    try {
        OutputName("{model}.png").check_frames(24);
    } catch (const OutputNameError& e) {
        EXPECT_NE(std::string(e.what()).find("24 frames needs {frame}"), std::string::npos) << e.what();
    }
}

class OutputNameCli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lambert-output-name-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    bool empty() const { return fs::is_empty(dir_); }
    fs::path dir_;
};

TEST_F(OutputNameCli, BadTemplatesExitTwoBeforeAnyFile) {
    // VK_DRIVER_FILES pointing nowhere: a refusal must come before the device (which would be exit 5).
    const std::string no_driver = "VK_DRIVER_FILES=/nonexistent.json";
    for (const std::string& bad : {std::string("'f-{frme}.png'"), std::string("'f-{frame.png'"),
                                   std::string("'f-frame}.png'"), std::string("'f-{frame:x}.png'")}) {
        const auto r = test::run_lambert("render --size 8x8 -o " + (dir_ / "").string() + bad, no_driver);
        EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
        EXPECT_NE(r.output.find("-o '"), std::string::npos) << r.output;
    }
    const auto r = test::run_lambert("render --size 8x8 --frames 3 -o '" + (dir_ / "{model}.png").string() + "'", no_driver);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("needs {frame}"), std::string::npos) << r.output;
    EXPECT_TRUE(empty());
}

}  // namespace
}  // namespace lambert
