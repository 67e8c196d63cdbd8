// Faults and limits through the real command line: each one ends with a clear message, its own
// non-zero exit code (docs/cli.md, "Exit codes") and no partial output. Also: the same command
// twice gives byte-identical PNGs.
//
// CI runs as root, where permission bits do not stop writes; the cases below fail for root too
// (a regular file as parent folder, a FIFO as target, a file-size limit, a full tmpfs). The
// read-only-folder case is only meaningful for other users and skips itself as root; the tmpfs
// case skips itself where mounting is not permitted.
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "support/cli.hpp"
#include "support/process.hpp"

#include "image/png_io.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

using Result = test::CliResult;

// Runs `sh -c "<prefix> exec lambert <args>"`, so that a test can set environment variables,
// limits or signal dispositions in `prefix`.
Result run_sh(const std::string& prefix, const std::string& args) { return test::run_lambert(args, prefix + " exec"); }

Result run(const std::string& args) { return run_sh("", args); }

// Starts lambert with `args`, sends `sig` `delay` after lambert has installed its handler, and
// returns the exit code and output.
Result run_and_signal(const std::vector<std::string>& args, int sig,
                      std::chrono::milliseconds delay = std::chrono::milliseconds(0)) {
    test::ProcessOptions options;
    options.signal = sig;
    options.signal_delay = delay;
    const test::ProcessResult p = test::run_process(args, options);
    return {p.exit_code, p.output};
}

std::size_t entries(const fs::path& dir) {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
    return n;
}

class Faults : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lambert-faults-" + std::to_string(::getpid()));
        fs::create_directories(dir_ / "out");
    }
    void TearDown() override {
        if (mounted_) ::umount2((dir_ / "out").c_str(), MNT_DETACH);
        fs::permissions(dir_ / "out", fs::perms::owner_all, fs::perm_options::add);
        fs::remove_all(dir_);
    }
    fs::path out(const std::string& name = "x.png") const { return dir_ / "out" / name; }

    fs::path dir_;
    bool mounted_ = false;
};

// ---- Ctrl-C and SIGTERM ----

TEST_F(Faults, SigintStopsAtASafePointWithExit130AndNoFile) {
    const Result r = run_and_signal({"render", "--validation", "--size", "1024x1024", "-o", out().string()}, SIGINT);
    EXPECT_EQ(r.exit_code, 130) << r.output;
    EXPECT_NE(r.output.find("interrupted by SIGINT"), std::string::npos) << r.output;
    EXPECT_EQ(entries(dir_ / "out"), 0u) << "neither the PNG nor its temporary file may remain";
}

TEST_F(Faults, SigintDuringTheRenderStopsAtTheNextSafePoint) {
    // 8192x4096 takes over a second on lavapipe: the signal arrives while pipelines are built or
    // the frame is rendered or encoded, and the run stops at the next safe point.
    const Result r = run_and_signal({"render", "--validation", "--size", "8192x4096", "-o", out().string()}, SIGINT,
                                    std::chrono::milliseconds(250));
    EXPECT_EQ(r.exit_code, 130) << r.output;
    EXPECT_EQ(entries(dir_ / "out"), 0u);
}

TEST_F(Faults, SigintBetweenFramesLeavesOnlyWholeFrames) {
    const Result r = run_and_signal(
        {"render", "--validation", "--frames", "2000", "--size", "64x48", "-o", out().string()}, SIGINT,
        std::chrono::milliseconds(400));
    EXPECT_EQ(r.exit_code, 130) << r.output;
    std::size_t frames = 0;
    for (const auto& e : fs::directory_iterator(dir_ / "out")) {
        const std::string name = e.path().filename().string();
        EXPECT_NE(name.front(), '.') << "a temporary file remains: " << name;
        EXPECT_EQ(read_png(e.path()).width, 64u) << name;  // every frame on disk is whole
        ++frames;
    }
    EXPECT_LT(frames, 2000u) << "the capture did not stop";
}

TEST_F(Faults, SigtermGives143AndKeepsTheOldFile) {
    { std::ofstream(out()) << "old"; }
    const Result r = run_and_signal({"render", "--validation", "--size", "1024x1024", "-o", out().string()}, SIGTERM);
    EXPECT_EQ(r.exit_code, 143) << r.output;
    EXPECT_EQ(read_all(out()), "old") << "an interrupted run must not touch an existing output";
    EXPECT_EQ(entries(dir_ / "out"), 1u);
}

TEST_F(Faults, CancelledPngWriteRemovesItsTemporaryFile) {
    std::vector<uint8_t> px(4 * 300 * 300, 128);
    const ImageView8 view{px.data(), 300, 300, 4 * 300};
    { std::ofstream(out()) << "old"; }
    int polls = 0;
    EXPECT_THROW(write_png(out(), view, [&] { return ++polls > 2; }), WriteCancelled);  // mid-image
    EXPECT_EQ(read_all(out()), "old");
    EXPECT_THROW(write_png(out(), view, [&] { return polls++ > 7; }), WriteCancelled);  // just before the rename
    EXPECT_EQ(read_all(out()), "old");
    EXPECT_EQ(entries(dir_ / "out"), 1u);
    write_png(out(), view, [] { return false; });
    EXPECT_EQ(read_png(out()).width, 300u);
}

// ---- outputs that cannot be written (exit 4, no partial file) ----

TEST_F(Faults, ParentThatIsARegularFileFailsEvenForRoot) {
    { std::ofstream(dir_ / "out" / "file") << "x"; }
    const fs::path target = dir_ / "out" / "file" / "x.png";
    const Result r = run("render --validation --size 32x32 -o " + target.string());
    EXPECT_EQ(r.exit_code, 4) << r.output;
    EXPECT_NE(r.output.find(target.string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("Not a directory"), std::string::npos) << r.output;
}

TEST_F(Faults, DeviceOrFifoTargetIsRefusedNotReplaced) {
    // /dev/full itself is not used as the target: as root, a regression would rename a PNG over
    // the device node. A FIFO takes the same path through write_png.
    ASSERT_EQ(::mkfifo(out("fifo").c_str(), 0644), 0);
    const Result r = run("render --validation --size 32x32 -o " + out("fifo").string());
    EXPECT_EQ(r.exit_code, 4) << r.output;
    EXPECT_NE(r.output.find("not a regular file"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_fifo(out("fifo")));
    EXPECT_EQ(entries(dir_ / "out"), 1u);
    const Result d = run("render --validation --size 32x32 -o " + (dir_ / "out").string());  // a folder
    EXPECT_EQ(d.exit_code, 4) << d.output;
}

TEST_F(Faults, FileSizeLimitMidWriteLeavesNothing) {
    // RLIMIT_FSIZE of 2 or 4 KiB (`ulimit -f` counts 512- or 1024-byte blocks, by shell) with
    // SIGXFSZ ignored: write() fails with EFBIG part-way through the 16 KB PNG, for root too.
    const Result r =
        run_sh("ulimit -f 4; trap '' XFSZ;", "render --validation --size 256x256 -o " + out().string());
    EXPECT_EQ(r.exit_code, 4) << r.output;
    EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
    EXPECT_EQ(entries(dir_ / "out"), 0u);
}

TEST_F(Faults, FullDiskLeavesNothing) {
    if (::mount("tmpfs", (dir_ / "out").c_str(), "tmpfs", 0, "size=64k") != 0)
        GTEST_SKIP() << "cannot mount a 64 KiB tmpfs here (needs root and CAP_SYS_ADMIN): " << std::strerror(errno);
    mounted_ = true;
    const Result r = run("render --validation --size 1024x1024 -o " + out().string());  // about 150 KB of PNG
    EXPECT_EQ(r.exit_code, 4) << r.output;
    EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
    EXPECT_EQ(entries(dir_ / "out"), 0u);
}

TEST_F(Faults, ReadOnlyFolderForOrdinaryUsers) {
    if (::geteuid() == 0) GTEST_SKIP() << "running as root: permission bits do not stop root (see the cases above)";
    fs::permissions(dir_ / "out", fs::perms::owner_read | fs::perms::owner_exec);
    const Result r = run("render --validation --size 32x32 -o " + out().string());
    EXPECT_EQ(r.exit_code, 4) << r.output;
    EXPECT_NE(r.output.find("Permission denied"), std::string::npos) << r.output;
}

// ---- environment and input limits ----

TEST_F(Faults, MissingValidationLayerIsExit5) {
    const Result r = run_sh("VK_LAYER_PATH=/nonexistent XDG_DATA_DIRS=/nonexistent VK_ADD_LAYER_PATH= ",
                            "render --validation --size 32x32 -o " + out().string());
    EXPECT_EQ(r.exit_code, 5) << r.output;
    EXPECT_NE(r.output.find("VK_LAYER_KHRONOS_validation"), std::string::npos) << r.output;
    EXPECT_EQ(entries(dir_ / "out"), 0u);
}

TEST_F(Faults, SizeAboveTheDeviceLimitIsAUsageError) {
    const Result r = run("render --validation --size 16x1000000 -o " + out().string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--size"), std::string::npos) << r.output;
    EXPECT_EQ(entries(dir_ / "out"), 0u);
}

TEST_F(Faults, AccessorClaimingBillionsOfVerticesIsRefusedBeforeAllocating) {
    // 3e9 VEC3 floats would be 36 GB of file and 72 GB as doubles; the buffer has 36 bytes.
    const fs::path model = dir_ / "huge.gltf";
    std::ofstream(model) << R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3000000000,"type":"VEC3"}],
      "bufferViews":[{"buffer":0,"byteLength":36}],
      "buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";
    // Without the fix the process would try to allocate tens of GB: cap its address space so a
    // regression fails as "out of memory" instead of starving the machine (not under ASan,
    // which reserves terabytes of address space for its shadow memory).
#if defined(__SANITIZE_ADDRESS__)
    const std::string limit;
#else
    const std::string limit = "ulimit -v 4000000;";
#endif
    const auto start = std::chrono::steady_clock::now();
    const Result r = run_sh(limit, "render " + model.string() + " --size 32x32 -o " + out().string());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("3000000000 elements"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("exceeds the byteLength 36"), std::string::npos) << r.output;
    EXPECT_LT(seconds, 20.0);
    EXPECT_EQ(entries(dir_ / "out"), 0u);
}

// ---- determinism ----

TEST_F(Faults, SameCommandTwiceGivesByteIdenticalPngs) {
    const std::string src = LAMBERT_SOURCE_DIR;
    for (const std::string& scene : {std::string("default"), src + "/assets/scenes/shapes.json",
                                    src + "/assets/models/box/Box.glb"}) {
        const std::string common = "render " + scene + " --validation --size 320x180 -o ";
        const Result a = run(common + out("a.png").string());
        const Result b = run(common + out("b.png").string());
        ASSERT_EQ(a.exit_code, 0) << a.output;
        ASSERT_EQ(b.exit_code, 0) << b.output;
        const std::string pa = read_all(out("a.png")), pb = read_all(out("b.png"));
        EXPECT_GT(pa.size(), 100u);
        EXPECT_TRUE(pa == pb) << scene << ": two runs differ";
    }
}

}  // namespace
}  // namespace lambert
