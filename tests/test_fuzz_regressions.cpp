// Replays every input under tests/data/fuzz-regressions/<format>/ (format: scene, obj, gltf)
// through the fuzz targets' own entry point, fuzz/harness.hpp's load_input. Each file is one
// test. The fuzzers' contract holds for each (it loads or is refused with InputError, without a
// crash, a sanitizer report in the ASan build, another exception, or more than 10 s), and so does
// the fix it was added for: every file has its expected outcome below, refused with a fragment of
// the message that names the reason. An input that loads where a refusal is expected (the OBJ
// int-range check removed: `f 1 2 99999999999999999999` loading as the wrong triangle) fails.
// New findings of `fuzz/run.sh` are added here as regression inputs (see fuzz/README.md), with
// their expected outcome.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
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

// Each input's expected outcome: refused, with this fragment in the InputError's message (an
// empty fragment would mean "loads"; none of the current inputs does).
const std::map<std::string, std::string>& expected_refusals() {
    static const std::map<std::string, std::string> expected = {
        {"60-primitives-reading-4M-unbacked-vertices.gltf", "without a bufferView: the file's accessors without one hold more than 1048576"},
        {"accessor-claims-3e9-vertices.gltf", "3000000000 elements (36000000000 bytes) exceeds the byteLength 36"},
        {"coordinate-1e400.obj", "'1e400' is not a finite number"},
        {"face-index-above-int-max.obj", "face index '99999999999999999999' is not an integer in the range of int"},
        {"face-index-below-int-min.obj", "face index '-99999999999999999999' is not an integer in the range of int"},
        {"face-with-300-vertices.obj", "a face with 300 vertices; at most 255"},
        {"mtl-exponent-2147483648.obj", "fuzz.mtl: line 2: '1e-2147483648' has an exponent of more than 9 digits"},
        {"normal-index-out-of-int-range.obj", "face index '99999999999' is not an integer in the range of int"},
        {"vertex-exponent-2147483648.obj", "'.8e-2147483648-vt' has an exponent of more than 9 digits"},
        {"brackets-nested-100000-deep.json", "nodes[0]: must be an object"},
        {"file-name-too-long.json", "the file name is too long"},
        {"groups-doubling-26-levels.json", "expands to more than 65536 nodes"},
        {"three-spheres-4096-segments.json", "would have 16785409 vertices; at most 4194304"},
    };
    return expected;
}

class FuzzRegression : public ::testing::TestWithParam<Input> {};

TEST_P(FuzzRegression, LoadsOrIsRefusedWithInputError) {
    const Input& in = GetParam();
    std::ifstream f(in.path, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
    const auto start = std::chrono::steady_clock::now();
    const auto* data = reinterpret_cast<const uint8_t*>(bytes.data());
    std::string refusal;
    const bool loaded = fuzz::load_input(fuzz::format_from_name(in.format), data, bytes.size(), &refusal);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s: %s in %.3f s%s%s\n", in.path.filename().c_str(), loaded ? "loaded" : "refused (InputError)", seconds,
                loaded ? "" : ": ", refusal.c_str());
    EXPECT_LT(seconds, 10.0) << "the fuzzers' -timeout";
    const auto expected = expected_refusals().find(in.path.filename().string());
    ASSERT_NE(expected, expected_refusals().end()) << "no expected outcome for " << in.path.filename();
    if (expected->second.empty()) {
        EXPECT_TRUE(loaded) << refusal;
    } else {
        EXPECT_FALSE(loaded) << "expected a refusal naming '" << expected->second << "'";
        EXPECT_NE(refusal.find(expected->second), std::string::npos) << "expected '" << expected->second << "' in: " << refusal;
    }
}

TEST(FuzzRegressions, EveryExpectedOutcomeHasItsInput) {
    const auto all = inputs();
    for (const auto& [name, fragment] : expected_refusals())
        EXPECT_TRUE(std::any_of(all.begin(), all.end(), [&](const Input& i) { return i.path.filename() == name; }))
            << name << " is expected but missing";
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
