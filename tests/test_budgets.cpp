// Small files that ask for huge work are refused before the work (docs/reliability.md,
// "Budgets"): each case is generated here as the attack describes it, run through the CLI, and
// its peak memory (getrusage of the child) held against the budget.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "support/cli.hpp"
#include "support/process.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;
using test::ProcessResult;

// One triangle as an embedded buffer: 3 float positions (0,0,0), (1,0,0), (0,1,0).
const char* kTriangleBuffer = R"({"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA","byteLength":36})";
const char* kTriangleAccessor = R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]})";

std::string triangle_gltf(const std::string& extra_top, const std::string& primitives, const std::string& nodes,
                          const std::string& roots) {
    return std::string(R"({"asset":{"version":"2.0"},"buffers":[)") + kTriangleBuffer +
           R"(],"bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[)" + kTriangleAccessor + "]," + extra_top +
           R"("meshes":[{"primitives":[)" + primitives + R"(]}],"nodes":[)" + nodes + R"(],"scenes":[{"nodes":[)" + roots +
           "]}]}";
}

std::string repeat(const std::string& item, int n, const std::function<std::string(int)>& at = {}) {
    std::string s;
    for (int i = 0; i < n; ++i) s += (i ? "," : "") + (at ? at(i) : item);
    return s;
}

class Budgets : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lambert-budgets-" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path file(const std::string& name, const std::string& bytes) const {
        std::ofstream(dir_ / name, std::ios::binary) << bytes;
        return dir_ / name;
    }
    ProcessResult render(const fs::path& input, std::vector<std::string> extra = {}) const {
        std::vector<std::string> args{"render", input.string(), "--size", "64x64", "-o", (dir_ / "out.png").string()};
        args.insert(args.end(), extra.begin(), extra.end());
        return test::run_process(args);
    }
    fs::path dir_;
};

constexpr long kMiB = 1024;  // ru_maxrss is in KiB

// Peak memory of an ordinary run: one triangle rendered at the same size. Each attack is held
// against it plus a margin, so that the bound means the same in a release and a sanitizer build
// (ASan's redzones and quarantine add a constant, not gigabytes).
long baseline_rss_kib(const fs::path& dir) {
    static const long rss = [&] {
        std::ofstream(dir / "baseline.gltf") << triangle_gltf("", R"({"attributes":{"POSITION":0}})", R"({"mesh":0})", "0");
        const ProcessResult r = test::run_process(
            {"render", (dir / "baseline.gltf").string(), "--size", "64x64", "-o", (dir / "baseline.png").string()});
        EXPECT_EQ(r.exit_code, 0) << r.output;
        return r.max_rss_kib;
    }();
    return rss;
}

TEST_F(Budgets, GltfOfNineMillionDrawsIsRefusedWithinMegabytes) {
    // 3,000 nodes x one mesh of 3,000 primitives sharing one geometry: 9e6 draws from ~140 KB.
    const std::string prims = repeat(R"({"attributes":{"POSITION":0}})", 3000);
    const std::string nodes = repeat(R"({"mesh":0})", 3000);
    const std::string roots = repeat("", 3000, [](int i) { return std::to_string(i); });
    const ProcessResult r = render(file("draws.gltf", triangle_gltf("", prims, nodes, roots)));
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("more than 65536 draws"), std::string::npos) << r.output;
    EXPECT_LT(r.max_rss_kib, baseline_rss_kib(dir_) + 200 * kMiB);  // was 14.3 GB
}

TEST_F(Budgets, ObjOfAMillionObjectsIsRefusedBeforeParsing) {
    std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (int i = 0; i < 1000000; ++i) obj += "o o" + std::to_string(i) + "\nf 1 2 3\n";
    const ProcessResult r = render(file("objects.obj", obj));
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("1000000 objects or groups with faces"), std::string::npos) << r.output;
    EXPECT_LT(r.max_rss_kib, baseline_rss_kib(dir_) + 200 * kMiB);  // was 13.9 GB
}

TEST_F(Budgets, AGigabyteMtlIsRefusedUnread) {
    file("big.obj", "mtllib big.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m\nf 1 2 3\n");
    file("big.mtl", "newmtl m\nKd 1 0 0\n");
    fs::resize_file(dir_ / "big.mtl", std::uintmax_t{1} << 30);  // sparse: no disk used
    const ProcessResult r = render(dir_ / "big.obj");
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("bytes a file of this kind may have"), std::string::npos) << r.output;
    EXPECT_LT(r.max_rss_kib, baseline_rss_kib(dir_) + 100 * kMiB);  // reading it costs 1 GiB and more
}

TEST_F(Budgets, OneMtlUnderTwentyNamesIsReadOnce) {
    // 12 MB of material file named 20 ways (and once through a hard link); the input budget of
    // 20 MB would be exceeded on the second read if the file were read per name.
    file("m.mtl", "newmtl m\nKd 1 0 0\n#" + std::string(12 << 20, 'x') + "\n");
    fs::create_directories(dir_ / "sub");
    fs::create_hard_link(dir_ / "m.mtl", dir_ / "hard.mtl");
    std::string obj = "mtllib hard.mtl\n";
    for (int k = 0; k < 19; ++k) {
        std::string name = "m.mtl";
        for (int j = 0; j < k; ++j) name = (j % 2 ? "./" : "sub/../") + name;
        obj += "mtllib " + name + "\n";
    }
    obj += "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m\nf 1 2 3\n";
    const ProcessResult r = render(file("spell.obj", obj), {"--max-input-bytes", "20000000"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    // And the budget is real: 12 MB do not fit in 10 MB.
    const ProcessResult small = render(dir_ / "spell.obj", {"--max-input-bytes", "10000000"});
    EXPECT_EQ(small.exit_code, 3) << small.output;
    EXPECT_NE(small.output.find("past its budget of 10000000 bytes"), std::string::npos) << small.output;
}

TEST_F(Budgets, TextureImagesAreNeverRead) {
    std::string images;
    for (int i = 0; i < 20; ++i) {
        file("img" + std::to_string(i) + ".png", "");
        fs::resize_file(dir_ / ("img" + std::to_string(i) + ".png"), 200u << 20);
        images += std::string(i ? "," : "") + R"({"uri":"img)" + std::to_string(i) + R"(.png"})";
    }
    const std::string gltf = triangle_gltf(R"("images":[)" + images + "],", R"({"attributes":{"POSITION":0}})",
                                           R"({"mesh":0})", "0");
    const ProcessResult r = render(file("images.gltf", gltf), {"--max-input-bytes", "100000"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_LT(r.max_rss_kib, baseline_rss_kib(dir_) + 100 * kMiB);  // reading them costs 4 GB
}

TEST_F(Budgets, TrianglesPerFrameHaveABudget) {
    // 20 draws of a 4M-triangle sphere: within every other limit, 84M triangles a frame.
    std::string nodes;
    for (int i = 0; i < 20; ++i)
        nodes += std::string(i ? "," : "") + R"({"mesh": {"type": "sphere", "segments": 4096, "rings": 512}})";
    const ProcessResult r = render(file("heavy.json", R"({"nodes": [)" + nodes + "]}"));
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("triangles a frame; at most 67108864"), std::string::npos) << r.output;
}

TEST_F(Budgets, ModelLightsAboveThePipelineLimitAreAnInputError) {
    // 257 KHR_lights_punctual directional lights, one more than the pipelines hold: once an
    // internal error (exit 1), now exit 3, refused while the file is read.
    const std::string lights = repeat(R"({"type":"directional"})", 257);
    const std::string nodes = std::string(R"({"mesh":0},)") +
                              repeat("", 257, [](int i) { return R"({"extensions":{"KHR_lights_punctual":{"light":)" + std::to_string(i) + "}}}"; });
    const std::string roots = repeat("", 258, [](int i) { return std::to_string(i); });
    const std::string gltf =
        triangle_gltf(R"("extensionsUsed":["KHR_lights_punctual"],"extensions":{"KHR_lights_punctual":{"lights":[)" + lights +
                          "]}},",
                      R"({"attributes":{"POSITION":0}})", nodes, roots);
    const ProcessResult r = render(file("lights.gltf", gltf));
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("more than 256 KHR_lights_punctual lights"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("at most 256 are supported"), std::string::npos) << r.output;
}

TEST_F(Budgets, PrimitivesSharingOneLargeAccessorCountEachCopy) {
    // One POSITION accessor of 300,000 vertices read by 40 primitives (each with its own three
    // indices): every primitive copies the 300,000 vertices, so the reads count 40 times.
    std::string bin(300000 * 12 + 12, '\0');
    const float tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::memcpy(bin.data(), tri, sizeof tri);
    const uint32_t idx[3] = {0, 1, 2};
    std::memcpy(bin.data() + 300000 * 12, idx, sizeof idx);
    file("big.bin", bin);
    std::string accessors = R"({"bufferView":0,"componentType":5126,"count":300000,"type":"VEC3"})";
    std::string prims;
    for (int i = 0; i < 40; ++i) {
        accessors += R"(,{"bufferView":1,"componentType":5125,"count":3,"type":"SCALAR"})";
        prims += std::string(i ? "," : "") + R"({"attributes":{"POSITION":0},"indices":)" + std::to_string(i + 1) + "}";
    }
    const std::string gltf = R"({"asset":{"version":"2.0"},"buffers":[{"uri":"big.bin","byteLength":)" +
                             std::to_string(bin.size()) + R"(}],"bufferViews":[{"buffer":0,"byteLength":3600000},
{"buffer":0,"byteOffset":3600000,"byteLength":12}],"accessors":[)" + accessors + R"(],"meshes":[{"primitives":[)" + prims +
                             R"(]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})";
    const ProcessResult r = render(file("shared.gltf", gltf));
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("read more than 33554432 accessor components"), std::string::npos) << r.output;
}

TEST_F(Budgets, OneFileAsManyBuffersCountsEveryCopy) {
    file("one.bin", std::string(1 << 20, '\x7f'));
    std::string buffers;
    for (int i = 0; i < 20; ++i) buffers += std::string(i ? "," : "") + R"({"uri":"one.bin","byteLength":1048576})";
    const std::string gltf = R"({"asset":{"version":"2.0"},"buffers":[)" + buffers + R"(],"nodes":[],"scenes":[{"nodes":[]}]})";
    const ProcessResult r = render(file("copies.gltf", gltf), {"--max-input-bytes", "10000000"});
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("buffers hold more than 10000000 bytes"), std::string::npos) << r.output;
}

TEST_F(Budgets, AModelUsedAThousandTimesNeedsNoThousandDescriptors) {
    fs::create_directories(dir_ / "models");
    file("models/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    std::string nodes;
    for (int i = 0; i < 600; ++i)
        nodes += std::string(i ? "," : "") + R"({"transform":[{"translate":[)" + std::to_string(i % 30) + ",0," +
                 std::to_string(i / 30) + R"(]}],"mesh":{"file":"models/tri.obj"}})";
    file("many.json", R"({"nodes":[)" + nodes + "]}");
    const test::CliResult r = test::run_lambert("render " + (dir_ / "many.json").string() + " --size 32x32 -o " +
                                                    (dir_ / "out.png").string(),
                                                "ulimit -n 256 &&");
    EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST_F(Budgets, AnEmptyMtllibNameIsNoFile) {
    const ProcessResult r = render(file("empty-mtl.obj", "mtllib \nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
}

}  // namespace
}  // namespace lambert
