// The command line's contract: exit codes, messages, and no output file on failure.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "support/cli.hpp"
#include <sys/wait.h>
#include <unistd.h>

namespace lambert {
namespace {

using test::run_lambert;

class Cli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() / ("lambert-cli-" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::filesystem::path dir_;
};

TEST_F(Cli, HelpExitsZeroAndNamesTheCommands) {
    const auto r = run_lambert("--help");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.output.find("render"), std::string::npos);
    const auto rr = run_lambert("render --help");
    EXPECT_EQ(rr.exit_code, 0);
    EXPECT_NE(rr.output.find("--size"), std::string::npos);
}

// --timings: each stage's line ends with the process's peak memory so far (the largest VmHWM
// read), which can only grow from one stage to the next (VmHWM itself can dip: stage_timer.hpp);
// the detail row and the total have none.
TEST_F(Cli, TimingsPrintThePeakMemoryOfEachStage) {
    const auto out = dir_ / "timed.png";
    const auto r = run_lambert("render --timings --size 32x32 -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::regex line(R"(timings: +(\S.*\S)\s+[0-9.]+ ms(  peak +([0-9.]+) MB)?\n)");
    double last = 0.0;
    int stages = 0;
    for (auto it = std::sregex_iterator(r.output.begin(), r.output.end(), line); it != std::sregex_iterator(); ++it) {
        const std::string name = (*it)[1];
        const bool detail = name.rfind("of which", 0) == 0 || name == "total (after main)";
        EXPECT_EQ((*it)[2].matched, !detail) << (*it)[0];
        if (!(*it)[2].matched) continue;
        const double peak = std::stod((*it)[3]);
        EXPECT_GT(peak, 1.0) << (*it)[0];
        EXPECT_GE(peak, last) << (*it)[0];
        last = peak;
        ++stages;
    }
    EXPECT_GE(stages, 5) << r.output;
}

TEST_F(Cli, ViewHelpListsTheKeys) {
    const auto r = run_lambert("view --help");
    if (r.exit_code != 0 && r.output.find("view") == std::string::npos) GTEST_SKIP() << "built without the viewer";
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("a: toggle ambient"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("r: reload scene and shaders"), std::string::npos) << r.output;
}

TEST_F(Cli, VersionNamesTheProjectVersion) {
    const auto r = run_lambert("--version");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.output.rfind("lambert 0.", 0), 0u) << r.output;  // "lambert X.Y.Z[ (git ...)]"
}

TEST_F(Cli, HelpSubcommandPrintsTheHelp) {
    const auto r = run_lambert("help");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.output.find("check-shaders"), std::string::npos) << r.output;
    const auto rr = run_lambert("help render");
    EXPECT_EQ(rr.exit_code, 0);
    EXPECT_NE(rr.output.find("--size"), std::string::npos) << rr.output;
}

TEST_F(Cli, UnknownOrMissingSubcommandNamesTheValidOnes) {
    // The viewer is optional: the list is checked up to it.
    const std::string list = "the subcommands are: render, ";
    const auto r = run_lambert("x");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("lambert: unknown subcommand 'x'; " + list), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("check-shaders, diff, bench"), std::string::npos) << r.output;
    const auto none = run_lambert("");
    EXPECT_EQ(none.exit_code, 2);
    EXPECT_NE(none.output.find("lambert: a subcommand is required; " + list), std::string::npos) << none.output;
    const auto help = run_lambert("help x");
    EXPECT_EQ(help.exit_code, 2);
    EXPECT_NE(help.output.find("unknown subcommand 'x'"), std::string::npos) << help.output;
}

TEST_F(Cli, MistypedOptionsAndSubcommandsGetASuggestion) {
    const std::string out = " -o " + (dir_ / "x.png").string();
    struct Case {
        std::string args, hint;
    };
    for (const Case& c : {Case{"render --sise 64x64", "unknown option '--sise'; did you mean --size?"},
                          Case{"render --frmaes 3", "unknown option '--frmaes'; did you mean --frames?"},
                          Case{"render --backgrund=1,0,0", "unknown option '--backgrund'; did you mean --background?"},
                          Case{"check-shaders --shader-dri=x", "unknown option '--shader-dri'; did you mean --shader-dir?"},
                          Case{"rendr", "unknown subcommand 'rendr' (did you mean render?)"},
                          Case{"help check-shader", "unknown subcommand 'check-shader' (did you mean check-shaders?)"}}) {
        const auto r = run_lambert(c.args + out);
        EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.output;
        EXPECT_NE(r.output.find(c.hint), std::string::npos) << c.args << ": " << r.output;
        EXPECT_FALSE(std::filesystem::exists(dir_ / "x.png")) << c.args;
    }
    // Nothing near: no guess.
    for (const std::string args : {"render --qqqqqqqq", "render --zz", "render --"}) {
        const auto r = run_lambert(args + out);
        EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
        EXPECT_EQ(r.output.find("did you mean"), std::string::npos) << args << ": " << r.output;
    }
}

TEST_F(Cli, BadSizesAreUsageErrorsWithNoOutput) {
    for (const char* size : {"0x10", "10x0", "-5x10", "10", "axb", "10x10x10", "99999999999x10", ""}) {
        const auto out = dir_ / "x.png";
        const auto r = run_lambert(std::string("render -o ") + out.string() + " --size '" + size + "'");
        EXPECT_EQ(r.exit_code, 2) << size << ": " << r.output;
        EXPECT_NE(r.output.find("--size"), std::string::npos) << r.output;
        EXPECT_FALSE(std::filesystem::exists(out)) << size;
    }
}

TEST_F(Cli, SizeAboveTheDeviceLimitIsRefusedClearly) {
    const auto out = dir_ / "x.png";
    const auto r = run_lambert("render -o " + out.string() + " --size 100000x16");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("outside"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(Cli, UnwritableOutputIsAnOutputErrorAndLeavesNothing) {
    const auto out = dir_ / "missing-folder" / "x.png";
    const auto r = run_lambert("render -o " + out.string() + " --size 32x32");
    EXPECT_EQ(r.exit_code, 4) << r.output;
    EXPECT_NE(r.output.find(out.string()), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out.parent_path()));
}

TEST_F(Cli, NoVulkanDriverIsAClearMessage) {
    const auto out = dir_ / "x.png";
    const auto r = run_lambert("render -o " + out.string() + " --size 32x32",
                               "VK_DRIVER_FILES=/nonexistent.json VK_ICD_FILENAMES=/nonexistent.json");
    EXPECT_EQ(r.exit_code, 5) << r.output;
    EXPECT_NE(r.output.find("no Vulkan"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(Cli, ExplainNamesTheVariantAndWhy) {
    const auto out = dir_ / "x.png";
    const auto r = run_lambert("render --explain -o " + out.string() + " --size 64x48");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("variant: full"), std::string::npos) << r.output;
    EXPECT_TRUE(std::filesystem::exists(out));
}

// A glTF whose 98 double-sided draws use one closed sphere: --explain reports the back-face
// culling of closed meshes, and --draw-back-faces turns it off (the pixels of the two runs differ
// only at silhouette depth ties, tests/test_closed_culling.cpp).
TEST_F(Cli, ExplainReportsClosedMeshCulling) {
    const std::string model = std::string(LAMBERT_SOURCE_DIR) +
                              "/assets/models/metal-rough-spheres-notex/MetalRoughSpheresNoTextures.glb";
    const auto out = dir_ / "spheres.png";
    auto r = run_lambert("render " + model + " --explain -o " + out.string() + " --size 96x96");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("double-sided draws: 98; meshes closed and facing outward among theirs: 1 (their back "
                            "faces are culled"),
              std::string::npos)
        << r.output;
    r = run_lambert("render " + model + " --explain --draw-back-faces -o " + out.string() + " --size 96x96");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("back faces drawn: --draw-back-faces"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace lambert
