// The whole malformed corpus (tests/data/bad: OBJ, glTF, GLB from other projects' test suites,
// and tests/data/bad_scenes) through the real command line, `lambert render FILE -o OUT`.
// Each run must end as expected for its file: a clear refusal (exit 3, the file named in the
// message, no output file), or, for the few files of the corpus that are in fact usable (the list
// in support/bad_corpus.hpp, which test_import_bad shares), a PNG that decodes. Never a crash, a
// hang (each run is limited to 60 s) or a partial output file. A file that renders without being
// on the list fails: a reader that stopped refusing it (unknown JSON keys accepted, say) is a bug.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "image/png_io.hpp"
#include "support/bad_corpus.hpp"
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
    const fs::path bad = fs::path(LAMBERT_SOURCE_DIR) / "tests" / "data" / "bad";
    const bool usable = test::usable_bad_files().count(fs::relative(input, bad).generic_string()) != 0;
    EXPECT_EQ(code, usable ? 0 : 3) << (usable ? "a usable file of the corpus must render: " : "must be refused: ") << text;
    if (code == 0) {
        EXPECT_NO_THROW(read_png(out)) << input;
        std::printf("[corpus] %s: rendered\n", input.filename().c_str());
    } else {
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
