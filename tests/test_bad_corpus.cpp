// The whole malformed corpus (tests/data/bad: OBJ, glTF, GLB from other projects' test suites,
// and tests/data/bad_scenes) through the real command line, `lambert render FILE -o OUT`.
// Each run must end in one of two ways: a clear refusal (exit 3, the file named in the message,
// no output file), or — where the file is in fact usable — a PNG that decodes. Never a crash,
// a hang (each run is limited to 60 s) or a partial output file.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "image/png_io.hpp"
#include "support/cli.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> corpus() {
    std::vector<fs::path> files;
    const fs::path root = fs::path(LAMBERT_SOURCE_DIR) / "tests" / "data";
    for (const char* folder : {"bad", "bad_scenes"})
        for (const auto& e : fs::recursive_directory_iterator(root / folder)) {
            const std::string ext = e.path().extension().string();
            if (ext == ".obj" || ext == ".gltf" || ext == ".glb" || ext == ".json") files.push_back(e.path());
        }
    std::sort(files.begin(), files.end());
    return files;
}

class BadCorpus : public ::testing::TestWithParam<fs::path> {};

TEST_P(BadCorpus, RefusedClearlyOrRenderedNeverCrashes) {
    const fs::path input = GetParam();
    const fs::path dir = fs::temp_directory_path() / ("lambert-bad-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path out = dir / "out.png";
    const test::CliResult r = test::run_lambert(
        "render '" + input.string() + "' -o '" + out.string() + "' --size 64x48 --validation", "timeout 60");
    const std::string& text = r.output;
    ASSERT_NE(r.exit_code, -1) << "killed by a signal: " << text;
    const int code = r.exit_code;
    ASSERT_NE(code, 124) << "hung (timeout): " << input;
    if (code == 0) {
        EXPECT_NO_THROW(read_png(out)) << input;
        std::printf("[corpus] %s: rendered\n", input.filename().c_str());
    } else {
        EXPECT_EQ(code, 3) << text;
        EXPECT_NE(text.find(input.filename().string()), std::string::npos) << "message must name the file: " << text;
        EXPECT_FALSE(fs::exists(out)) << "no output file on failure";
        std::printf("[corpus] %s: %s", input.filename().c_str(), text.c_str());
    }
    std::size_t leftovers = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++leftovers;
    EXPECT_EQ(leftovers, code == 0 ? 1u : 0u) << "temporary files left behind";
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Files, BadCorpus, ::testing::ValuesIn(corpus()), [](const auto& param) {
    std::string name = param.param.parent_path().filename().string() + "_" + param.param.filename().string();
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
});

}  // namespace
}  // namespace lambert
