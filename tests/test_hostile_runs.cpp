// What a service rendering untrusted models relies on besides the budgets (docs/reliability.md):
// a signal or --timeout ends `render` promptly at any point, also inside a long frame; a model
// name swapped for a FIFO cannot block it; and an output file never exists under a temporary
// name, keeps the mode of the file it replaces, and may be as long as NAME_MAX.
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/inotify.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <linux/fs.h>  // RENAME_EXCHANGE

#include <gtest/gtest.h>

#include "image/png_io.hpp"
#include "support/process.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;
using test::ProcessOptions;
using test::ProcessResult;
using test::run_process;

class HostileRuns : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lambert-hostile-" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "out");
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path out(const std::string& name = "x.png") const { return dir_ / "out" / name; }
    std::vector<std::string> names_in_out() const {
        std::vector<std::string> n;
        for (const auto& e : fs::directory_iterator(dir_ / "out")) n.push_back(e.path().filename().string());
        return n;
    }
    // A frame of half a minute on lavapipe: 40 draws of an 8.2M-triangle sphere (within the
    // vertex budget; the triangle budget is raised for it).
    std::vector<std::string> long_frame_args() const {
        std::string nodes;
        for (int i = 0; i < 40; ++i)
            nodes += std::string(i ? "," : "") + R"({"mesh": {"type": "sphere", "segments": 4096, "rings": 1000}})";
        std::ofstream(dir_ / "long.json") << R"({"nodes": [)" + nodes + "]}";
        return {"render", (dir_ / "long.json").string(), "--size", "1280x720", "--max-triangles", "1000000000",
                "-o", out().string()};
    }
    fs::path dir_;
};

// The contract is "within 1 s"; the bound leaves room for a loaded CI machine and sanitizers.
constexpr double kPromptSeconds = 3.0;

TEST_F(HostileRuns, SigtermEndsALongRenderPromptlyAtAnyPoint) {
    for (const int delay_ms : {0, 1500, 3500}) {  // loading, uploading or inside the frame
        ProcessOptions o;
        o.signal = SIGTERM;
        o.signal_delay = std::chrono::milliseconds(delay_ms);
        const ProcessResult r = run_process(long_frame_args(), o);
        EXPECT_EQ(r.exit_code, 143) << "delay " << delay_ms << ": " << r.output;
        EXPECT_LT(r.seconds_after_signal, kPromptSeconds) << "delay " << delay_ms << ": " << r.output;
        EXPECT_TRUE(names_in_out().empty()) << "delay " << delay_ms;
    }
}

TEST_F(HostileRuns, SigintEndsALongRenderPromptly) {
    ProcessOptions o;
    o.signal = SIGINT;
    o.signal_delay = std::chrono::milliseconds(2500);
    const ProcessResult r = run_process(long_frame_args(), o);
    EXPECT_EQ(r.exit_code, 130) << r.output;
    EXPECT_LT(r.seconds_after_signal, kPromptSeconds) << r.output;
    EXPECT_TRUE(names_in_out().empty());
}

TEST_F(HostileRuns, TimeoutEndsTheRunWithItsOwnExitCode) {
    std::vector<std::string> args = long_frame_args();
    args.insert(args.end(), {"--timeout", "1"});
    const ProcessResult r = run_process(args);
    EXPECT_EQ(r.exit_code, 124) << r.output;
    EXPECT_NE(r.output.find("--timeout"), std::string::npos) << r.output;
    EXPECT_LT(r.seconds, 1.0 + kPromptSeconds) << r.output;
    EXPECT_TRUE(names_in_out().empty());
    // A run that ends in time is not affected.
    const ProcessResult quick = run_process({"render", "--size", "64x64", "--timeout", "60", "-o", out().string()});
    EXPECT_EQ(quick.exit_code, 0) << quick.output;
}

TEST_F(HostileRuns, AModelNameSwappedWithAFifoNeverBlocks) {
    // The name flips between a regular OBJ and a FIFO as fast as the kernel allows; lambert
    // opens once without blocking and decides on the opened descriptor: exit 0 or 3, never a hang.
    std::ofstream(dir_ / "race.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
    std::atomic<bool> stop{false};
    std::atomic<long> swaps{0};
    std::thread swapper([&] {
        const std::string a = (dir_ / "race.obj").string(), b = (dir_ / "fifo").string();
        while (!stop)
            if (::syscall(SYS_renameat2, AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0) ++swaps;
    });
    int rendered = 0, refused = 0;
    for (int round = 0; round < 40; ++round) {
        ProcessOptions o;
        o.kill_after = std::chrono::seconds(30);
        const ProcessResult r =
            run_process({"render", (dir_ / "race.obj").string(), "--size", "16x16", "-o", out().string()}, o);
        ASSERT_FALSE(r.killed) << "round " << round << " blocked";
        ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 3) << "round " << round << ": " << r.output;
        (r.exit_code == 0 ? rendered : refused)++;
    }
    stop = true;
    swapper.join();
    EXPECT_GT(swaps.load(), 40) << "the race did not run";
    std::printf("race: %d rendered, %d refused (not a regular file), %ld swaps\n", rendered, refused, swaps.load());
}

TEST_F(HostileRuns, ANewOutputNeverExistsUnderATemporaryName) {
    const int in = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    ASSERT_GE(in, 0);
    ASSERT_GE(::inotify_add_watch(in, (dir_ / "out").c_str(), IN_CREATE | IN_MOVED_TO), 0);
    const ProcessResult r = run_process({"render", "--size", "2048x2048", "-o", out().string()});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::set<std::string> created;
    alignas(inotify_event) char buf[65536];
    for (ssize_t n; (n = ::read(in, buf, sizeof buf)) > 0;)
        for (char* p = buf; p < buf + n;) {
            const auto* e = reinterpret_cast<const inotify_event*>(p);
            if (e->len) created.insert(e->name);
            p += sizeof(inotify_event) + e->len;
        }
    ::close(in);
    EXPECT_EQ(created, std::set<std::string>{"x.png"}) << "a name other than the output appeared in the folder";
}

TEST_F(HostileRuns, SigkillLeavesOnlyWholeFiles) {
    for (const int delay_ms : {150, 300, 450, 600, 900}) {
        fs::remove_all(dir_ / "out");
        fs::create_directories(dir_ / "out");
        // SIGKILL cannot be caught, so run_process's wait for a handler does not apply: fork here.
        const pid_t pid = ::fork();
        if (pid == 0) {
            const int devnull = ::open("/dev/null", O_WRONLY);
            ::dup2(devnull, 1);
            ::dup2(devnull, 2);
            ::execl(LAMBERT_BINARY, LAMBERT_BINARY, "render", "--size", "4096x4096", "-o", out().c_str(), nullptr);
            ::_exit(127);
        }
        ASSERT_GT(pid, 0);
        std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
        ::kill(pid, SIGKILL);
        int status = 0;
        ::waitpid(pid, &status, 0);
        for (const std::string& name : names_in_out()) {
            EXPECT_EQ(name, "x.png") << "delay " << delay_ms << ": a leftover " << name;
            if (name == "x.png") {
                EXPECT_EQ(read_png(out()).width, 4096u) << "delay " << delay_ms;
            }
        }
    }
}

TEST_F(HostileRuns, AReplacedOutputKeepsItsMode) {
    std::ofstream(out()) << "old";
    ASSERT_EQ(::chmod(out().c_str(), 0604), 0);
    const ProcessResult r = run_process({"render", "--size", "64x64", "-o", out().string()});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    struct stat st {};
    ASSERT_EQ(::stat(out().c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0604u);
    EXPECT_EQ(read_png(out()).width, 64u);
    EXPECT_EQ(names_in_out().size(), 1u);
}

TEST_F(HostileRuns, OutputNamesUpToNameMaxWork) {
    const std::string name = std::string(251, 'n') + ".png";  // 255 bytes: NAME_MAX
    const ProcessResult r = run_process({"render", "--size", "32x32", "-o", out(name).string()});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(read_png(out(name)).width, 32u);
    const ProcessResult again = run_process({"render", "--size", "16x16", "-o", out(name).string()});  // replace
    EXPECT_EQ(again.exit_code, 0) << again.output;
    EXPECT_EQ(read_png(out(name)).width, 16u);
    EXPECT_EQ(names_in_out().size(), 1u);
}

}  // namespace
}  // namespace lambert
