// The farm contract through the CLI (docs/farm.md): a frame renders byte-identically whichever
// task renders it (frame ranges and shards against one unsharded capture), --skip-existing
// leaves finished frames untouched (same inode and mtime) and renders the rest, a task stopped by
// SIGTERM leaves only whole frames that a rerun may skip, --summary reports what happened, and
// lavapipe really runs the thread count it is given.
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "farm/cpu_budget.hpp"
#include "image/png_io.hpp"
#include "support/cli.hpp"
#include "vk/context.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string bytes(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::set<std::string> names_in(const fs::path& dir) {
    std::set<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
    return out;
}

std::string frame_name(int k) {
    std::string n = std::to_string(k);
    return "t-" + std::string(4 - n.size(), '0') + n + ".png";
}

struct Identity {
    ino_t inode = 0;
    struct timespec mtime {};
    bool operator==(const Identity& o) const {
        return inode == o.inode && mtime.tv_sec == o.mtime.tv_sec && mtime.tv_nsec == o.mtime.tv_nsec;
    }
};

Identity identity(const fs::path& p) {
    struct stat st {};
    EXPECT_EQ(::stat(p.c_str(), &st), 0) << p;
    return {st.st_ino, st.st_mtim};
}

constexpr int kFrames = 24;

class FarmCli : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        // One unsharded capture: the reference every task's frames must equal byte for byte.
        reference_ = fs::temp_directory_path() / ("lambert-farm-ref-" + std::to_string(::getpid()));
        fs::create_directories(reference_);
        const auto r = test::run_lambert(common() + " -o '" + (reference_ / "t-{frame:04}.png").string() + "'");
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    static void TearDownTestSuite() { fs::remove_all(reference_); }
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lambert-farm-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    static std::string common() { return "render --validation --frames " + std::to_string(kFrames) + " --size 64x36"; }
    std::string out() const { return " -o '" + (dir_ / "t-{frame:04}.png").string() + "'"; }
    test::CliResult run(const std::string& args, const std::string& prefix = "") {
        return test::run_lambert(common() + out() + " " + args, prefix);
    }
    void expect_equal_to_reference(const std::string& name) {
        ASSERT_TRUE(fs::exists(dir_ / name)) << name;
        EXPECT_EQ(bytes(dir_ / name), bytes(reference_ / name)) << name << " differs from the unsharded capture";
    }
    static json summary(const fs::path& p) { return json::parse(std::ifstream(p)); }

    static inline fs::path reference_;
    fs::path dir_;
};

TEST_F(FarmCli, FrameRangeFramesEqualTheUnshardedCapture) {
    const auto r = run("--frame-range 3,5,10-20:5");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(names_in(dir_), (std::set<std::string>{frame_name(3), frame_name(5), frame_name(10), frame_name(15), frame_name(20)}));
    for (const int k : {3, 5, 10, 15, 20}) expect_equal_to_reference(frame_name(k));
}

TEST_F(FarmCli, ShardsAreDisjointContiguousAndTheirUnionIsTheCapture) {
    // 24 frames in 5 shards: 5, 5, 5, 5, 4 frames.
    std::set<std::string> seen;
    int next = 0;
    for (int i = 0; i < 5; ++i) {
        const fs::path s = dir_.parent_path() / ("lambert-farm-summary-" + std::to_string(::getpid()) + ".json");
        const auto r = run("--shard " + std::to_string(i) + "/5 --summary " + s.string());
        ASSERT_EQ(r.exit_code, 0) << r.output;
        const json j = summary(s);
        fs::remove(s);
        const int expected = i < 4 ? 5 : 4;
        EXPECT_EQ(j["frames_written"], expected) << j;
        EXPECT_EQ(j["shard"]["index"], i);
        EXPECT_EQ(j["shard"]["count"], 5);
        for (const json& f : j["frames"]) {
            EXPECT_EQ(f["frame"], next) << "shard " << i << " is the next contiguous chunk";
            EXPECT_TRUE(seen.insert(frame_name(next)).second) << frame_name(next) << " written by two shards";
            ++next;
        }
    }
    EXPECT_EQ(next, kFrames);
    EXPECT_EQ(names_in(dir_), names_in(reference_));
    for (int k = 0; k < kFrames; ++k) expect_equal_to_reference(frame_name(k));
}

TEST_F(FarmCli, KubernetesIndexedJobShardsByCompletionIndex) {
    for (int i = 0; i < 3; ++i) {
        const auto r = run("--shard env --shard-count 3", "env -u SLURM_ARRAY_TASK_ID JOB_COMPLETION_INDEX=" + std::to_string(i));
        ASSERT_EQ(r.exit_code, 0) << r.output;
        EXPECT_EQ(names_in(dir_).size(), std::size_t(8 * (i + 1))) << "8 frames a shard";
    }
    for (int k = 0; k < kFrames; ++k) expect_equal_to_reference(frame_name(k));
}

TEST_F(FarmCli, SkipExistingLeavesFinishedFramesAndRendersTheRest) {
    ASSERT_EQ(run("").exit_code, 0);
    for (const int k : {0, 7, 23}) fs::remove(dir_ / frame_name(k));
    std::map<int, Identity> before;
    for (int k = 0; k < kFrames; ++k)
        if (fs::exists(dir_ / frame_name(k))) before[k] = identity(dir_ / frame_name(k));
    ASSERT_EQ(before.size(), 21u);
    const fs::path s = dir_ / "summary.json";
    const auto r = run("--skip-existing --summary " + s.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const auto& [k, id] : before) EXPECT_EQ(identity(dir_ / frame_name(k)), id) << frame_name(k) << " was rewritten";
    for (int k = 0; k < kFrames; ++k) expect_equal_to_reference(frame_name(k));
    const json j = summary(s);
    EXPECT_EQ(j["frames_written"], 3);
    EXPECT_EQ(j["frames_skipped"], 21);
    std::set<int> written;
    for (const json& f : j["frames"])
        if (f["status"] == "written") written.insert(f["frame"].get<int>());
    EXPECT_EQ(written, (std::set<int>{0, 7, 23}));

    // Everything there: no device is opened, nothing is written. Without the flag, frames are
    // replaced (new inodes): the identity check above can see a rewrite.
    const auto again = run("--skip-existing --summary " + s.string());
    ASSERT_EQ(again.exit_code, 0) << again.output;
    EXPECT_TRUE(summary(s)["device"].is_null());
    EXPECT_EQ(summary(s)["frames_skipped"], 24);
    const Identity old = identity(dir_ / frame_name(5));
    ASSERT_EQ(run("--frame-range 5").exit_code, 0);
    EXPECT_FALSE(identity(dir_ / frame_name(5)) == old) << "a plain rerun replaces the file";
}

TEST_F(FarmCli, SummaryDescribesTheTask) {
    const fs::path s = dir_ / "s.json";
    const auto unix_now = [] { return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count(); };
    const double before = unix_now();
    const auto r = run("--frame-range 2-9 --shard 1/2 --summary " + s.string());
    const double after = unix_now();
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const json j = summary(s);
    EXPECT_LE(before, j["started_unix"].get<double>());
    EXPECT_LE(j["started_unix"].get<double>(), j["finished_unix"].get<double>());
    EXPECT_LE(j["finished_unix"].get<double>(), after);
    EXPECT_NEAR(j["finished_unix"].get<double>() - j["started_unix"].get<double>(), j["seconds"].get<double>(), 0.05);
    EXPECT_GT(j["cpu_seconds"].get<double>(), 0.0);
    EXPECT_EQ(j["lambert_summary"], 1);
    const auto version = test::run_lambert("--version");
    EXPECT_NE(version.output.find(j["version"].get<std::string>()), std::string::npos) << j["version"] << " vs " << version.output;
    EXPECT_NE(j["device"].get<std::string>().find("llvmpipe"), std::string::npos) << j;
    EXPECT_EQ(j["exit_status"], 0);
    EXPECT_TRUE(j["error"].is_null());
    EXPECT_EQ(j["frames_total"], kFrames);
    EXPECT_EQ(j["frames_selected"], 4);  // 2-9 is 8 frames; the second half is 6-9
    EXPECT_EQ(j["frames_written"], 4);
    EXPECT_EQ(j["frames_skipped"], 0);
    EXPECT_EQ(j["shard"]["from"], "--shard 1/2");
    double sum = 0;
    int k = 6;
    for (const json& f : j["frames"]) {
        EXPECT_EQ(f["frame"], k);
        EXPECT_EQ(f["file"], (dir_ / frame_name(k)).string());
        EXPECT_EQ(f["status"], "written");
        EXPECT_GT(f["seconds"].get<double>(), 0.0);
        sum += f["seconds"].get<double>();
        ++k;
    }
    EXPECT_GT(j["startup_seconds"].get<double>(), 0.0);
    EXPECT_LE(j["startup_seconds"].get<double>() + sum, j["seconds"].get<double>() + 1e-6);
}

TEST_F(FarmCli, SummaryRecordsAFailedTask) {
    const fs::path s = dir_ / "s.json";
    const auto r = test::run_lambert(common() + " -o '" + (dir_ / "missing" / "t-{frame:04}.png").string() + "' --summary " + s.string());
    EXPECT_EQ(r.exit_code, 4) << r.output;
    const json j = summary(s);
    EXPECT_EQ(j["exit_status"], 4);
    EXPECT_NE(j["error"].get<std::string>().find("missing"), std::string::npos) << j;
    EXPECT_EQ(j["frames_written"], 0) << j;
}

// A task stopped by SIGTERM (as scancel and a Kubernetes eviction stop one) exits 143 with a
// summary; every file it left is a whole frame equal to the reference, so a rerun with
// --skip-existing may skip them all, and it completes the set without touching them.
TEST_F(FarmCli, TerminatedTaskResumesWithSkipExisting) {
    const fs::path s = dir_ / "s.json";
    // 1,000 frames of a larger image take seconds: the signal comes in the middle.
    const std::string args = "render --frames 1000 --size 320x180 -o '" + (dir_ / "f-{frame:04}.png").string() + "'";
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        const std::string cmd = std::string("exec ") + LAMBERT_BINARY + " " + args + " --summary " + s.string();
        ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    const auto start = std::chrono::steady_clock::now();
    while (!fs::exists(dir_ / "f-0002.png") && std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ::kill(pid, SIGTERM);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 143);
    const json j = summary(s);
    EXPECT_EQ(j["exit_status"], 143);
    fs::remove(s);
    const int written = j["frames_written"].get<int>();
    ASSERT_GE(written, 3);
    ASSERT_LT(written, 1000) << "the signal came too late to stop the capture in the middle";
    std::set<std::string> listed;
    for (const json& f : j["frames"]) listed.insert(fs::path(f["file"].get<std::string>()).filename().string());
    EXPECT_EQ(names_in(dir_), listed) << "the files are exactly the frames the summary counts as written";
    std::map<std::string, Identity> before;
    for (const std::string& name : names_in(dir_)) {
        EXPECT_EQ(read_png(dir_ / name).width, 320u) << name << " is a whole PNG";
        before[name] = identity(dir_ / name);
    }
    // The rerun renders only the missing frames; a range keeps it short.
    const auto r = test::run_lambert(args + " --skip-existing --frame-range 0-" + std::to_string(written + 2) + " --summary " + s.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const auto& [name, id] : before) EXPECT_EQ(identity(dir_ / name), id) << name << " was rewritten";
    EXPECT_EQ(summary(s)["frames_skipped"], written);
    EXPECT_EQ(summary(s)["frames_written"], 3);
}

// lavapipe runs as many rasterizer threads as LP_NUM_THREADS says: the budget reaches it.
std::size_t llvmpipe_threads() {
    std::size_t n = 0;
    for (const auto& t : fs::directory_iterator("/proc/self/task")) {
        std::string comm;
        std::getline(std::ifstream(t.path() / "comm"), comm);
        n += comm.rfind("llvmpipe-", 0) == 0 ? 1 : 0;
    }
    return n;
}

TEST(LavapipeThreads, FollowLpNumThreads) {
    for (const unsigned cpus : {1u, 2u, 3u}) {  // LP_NUM_THREADS 1, 2, 3
        ::setenv("LP_NUM_THREADS", std::to_string(lavapipe_threads(cpus)).c_str(), 1);
        vk::ContextOptions options;
        options.validation = true;
        vk::Context ctx(options);
        if (std::string(ctx.properties().deviceName).find("llvmpipe") == std::string::npos) GTEST_SKIP() << "not lavapipe";
        // Each thread names itself once it runs, which on a loaded machine can come after the
        // device exists: wait up to 10 s for the count to settle on the expected one.
        std::size_t seen = llvmpipe_threads();
        for (int i = 0; i < 1000 && seen != cpus; ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
            seen = llvmpipe_threads();
        }
        EXPECT_EQ(seen, cpus) << cpus << " CPUs";
        EXPECT_EQ(ctx.message_counter()->total(), 0u);
    }
    ::unsetenv("LP_NUM_THREADS");
}

}  // namespace
}  // namespace lambert
