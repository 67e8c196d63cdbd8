// Replays every input under tests/data/fuzz-regressions/<format>/ (format: scene, obj, gltf)
// through the fuzz targets' own entry point, fuzz/harness.hpp's load_input. Each file is one
// test; the contract is the fuzzers': the input loads or is refused with InputError, without a
// crash, a sanitizer report (in the ASan build), another exception, or more than 10 s. New
// findings of `fuzz/run.sh` are added here as regression inputs (see fuzz/README.md).
#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "harness.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;

struct Input {
    std::string format;  // folder name: scene, obj or gltf
    fs::path path;
};

std::vector<Input> inputs() {
    std::vector<Input> out;
    const fs::path root = fs::path(LAMBERT_SOURCE_DIR) / "tests" / "data" / "fuzz-regressions";
    for (const char* format : {"scene", "obj", "gltf"}) {
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(root / format, ec))
            if (e.is_regular_file() && e.path().filename() != "README.md") out.push_back({format, e.path()});
    }
    std::sort(out.begin(), out.end(), [](const Input& a, const Input& b) { return a.path < b.path; });
    return out;
}

class FuzzRegression : public ::testing::TestWithParam<Input> {};

TEST_P(FuzzRegression, LoadsOrIsRefusedWithInputError) {
    const Input& in = GetParam();
    std::ifstream f(in.path, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
    const auto start = std::chrono::steady_clock::now();
    const auto* data = reinterpret_cast<const uint8_t*>(bytes.data());
    const bool loaded = fuzz::load_input(fuzz::format_from_name(in.format), data, bytes.size());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s: %s in %.3f s\n", in.path.filename().c_str(), loaded ? "loaded" : "refused (InputError)", seconds);
    EXPECT_LT(seconds, 10.0) << "the fuzzers' -timeout";
}

TEST(FuzzRegressions, EveryFormatHasInputs) {
    const auto all = inputs();  // one list: begin() and end() must come from the same vector
    for (const char* format : {"scene", "obj", "gltf"})
        EXPECT_TRUE(std::any_of(all.begin(), all.end(), [&](const Input& i) { return i.format == format; }))
            << "no regression inputs for " << format;
}

std::string test_name(const ::testing::TestParamInfo<Input>& info) {
    std::string name = info.param.format + "_" + info.param.path.filename().string();
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Inputs, FuzzRegression, ::testing::ValuesIn(inputs()), test_name);

}  // namespace
}  // namespace lambert
