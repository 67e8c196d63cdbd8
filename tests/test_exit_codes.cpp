// Every documented failure class (docs/cli.md, "Exit codes") driven through the real CLI: each
// ends with its own code and a message that names what failed, and none with 1 — exit 1 means a
// bug in lambert, so an input, output or machine problem that reaches it is a defect.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "support/cli.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;

struct FailureClass {
    const char* name;
    std::string prefix;   // shell: environment assignments
    std::string args;     // shell: lambert's arguments
    int exit_code;
    const char* message;  // a fragment the output must hold
};

class ExitCodes : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir() = fs::temp_directory_path() / ("lambert-exit-codes-" + std::to_string(::getpid()));
        fs::remove_all(dir());
        fs::create_directories(dir() / "m");
        std::ofstream(dir() / "file") << "x";
        std::ofstream(dir() / "m" / "out.gltf")
            << R"({"asset":{"version":"2.0"},"buffers":[{"uri":"../file","byteLength":1}]})";
    }
    static void TearDownTestSuite() { fs::remove_all(dir()); }
    static fs::path& dir() {
        static fs::path d;
        return d;
    }
};

std::vector<FailureClass> classes() {
    const std::string src = LAMBERT_SOURCE_DIR;
    const std::string d = (fs::temp_directory_path() / ("lambert-exit-codes-" + std::to_string(::getpid()))).string();
    const std::string out = " -o " + d + "/out.png";
    const std::string no_driver = "VK_DRIVER_FILES=/nonexistent.json VK_ICD_FILENAMES=/nonexistent.json";
    const std::string no_layer = "VK_LAYER_PATH=/nonexistent XDG_DATA_DIRS=/nonexistent VK_ADD_LAYER_PATH=";
    // The layer's best-practices checks, enabled through its documented environment variable,
    // report lambert's small allocations: a real validation message, so exit 6 is reachable.
    const std::string best_practices = "VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_BEST_PRACTICES_EXT";
    return {
        {"success", "", "render --size 32x32" + out, 0, ""},
        {"usage: bad size", "", "render --size 0x10" + out, 2, "--size"},
        {"usage: unknown option", "", "render --no-such-option" + out, 2, "no-such-option"},
        {"usage: a mistyped option", "", "render --camra-position=1,2,3" + out, 2,
         "unknown option '--camra-position'; did you mean --camera-position?"},
        {"usage: a mistyped subcommand", "", "rendr" + out, 2, "unknown subcommand 'rendr' (did you mean render?)"},
        {"usage: no subcommand", "", "", 2, ""},
        {"input: syntax", "", "render " + src + "/tests/data/bad_scenes/syntax.json" + out, 3, "not valid JSON"},
        {"input: missing file", "", "render " + d + "/none.obj" + out, 3, "no such file"},
        {"input: outside the folder", "", "render " + d + "/m/out.gltf" + out, 3, "resolves outside the folder"},
        {"input: too many lights", "", "render " + src + "/tests/data/bad_scenes/too-many-lights.json" + out, 3, "at most 256"},
        {"input: over a budget", "", "render --max-draws 2 " + src + "/assets/scenes/shapes.json" + out, 3, "draws"},
        {"input: not a scene", "", "render " + d + "/file" + out, 3, "not a built-in scene"},
        {"input: a folder", "", "render " + d + "/m" + out, 3, "m: is a folder; give a scene file"},
        {"output: parent is a file", "", "render --size 32x32 -o " + d + "/file/x.png", 4, "Not a directory"},
        {"output: a folder", "", "render --size 32x32 -o " + d, 4, "not a regular file"},
        {"machine: no driver", no_driver, "render --size 32x32" + out, 5, "Vulkan"},
        {"machine: no validation layer", no_layer, "render --validation --size 32x32" + out, 5, "VK_LAYER_KHRONOS_validation"},
        {"vulkan: a validation message", best_practices, "render --validation --size 32x32" + out, 6, "validation message"},
        {"shaders: compile error", "", "check-shaders " + src + "/tests/data/shaders/syntax_error.frag", 7, "syntax_error.frag"},
        {"shaders: a missing file", "", "check-shaders " + d + "/none.frag", 3, "no such file"},
    };
}

TEST_F(ExitCodes, EveryFailureClassHasItsCodeAndNoneIsAnInternalError) {
    for (const FailureClass& c : classes()) {
        const test::CliResult r = test::run_lambert(c.args, c.prefix);
        EXPECT_EQ(r.exit_code, c.exit_code) << c.name << ": " << r.output;
        EXPECT_NE(r.exit_code, 1) << c.name << " is reported as an internal error: " << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.name << ": expected '" << c.message << "' in " << r.output;
        EXPECT_EQ(r.output.find("internal error"), std::string::npos) << c.name << ": " << r.output;
    }
}

TEST_F(ExitCodes, TheViewerWithoutADisplayIsAMachineProblem) {
    if (test::run_lambert("view --help").exit_code != 0) GTEST_SKIP() << "built without the viewer";
    const test::CliResult r = test::run_lambert("view --frames 1", "env -u DISPLAY -u WAYLAND_DISPLAY");
    EXPECT_EQ(r.exit_code, 5) << r.output;
    EXPECT_NE(r.output.find("cannot open a window"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace lambert
