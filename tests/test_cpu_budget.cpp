// The CPU budget (farm/cpu_budget.hpp): cgroup quotas read from file trees laid out as the kernel
// documents them (Documentation/admin-guide/cgroup-v2.rst: cpu.max "$MAX $PERIOD";
// scheduler/sched-bwc.rst: cpu.cfs_quota_us / cpu.cfs_period_us, -1 for none;
// proc(5): /proc/self/cgroup and mountinfo), the affinity mask against the kernel's own
// (sched_setaffinity), and the CLI giving lavapipe that budget, seen in --summary.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sched.h>
#include <unistd.h>

#include "farm/cpu_budget.hpp"
#include "support/cli.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;

class CgroupTree : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() / ("lambert-cgroup-" + std::to_string(::getpid()) + "-" +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(root_ / "proc/self");
    }
    void TearDown() override { fs::remove_all(root_); }
    void write(const std::string& rel, const std::string& text) {
        fs::create_directories((root_ / rel).parent_path());
        std::ofstream(root_ / rel) << text;
    }
    fs::path root_;
};

// A pure cgroup v2 system (systemd, a recent Docker or Kubernetes node).
TEST_F(CgroupTree, V2TakesTheTightestQuotaOnThePath) {
    write("proc/self/mountinfo", "30 23 0:26 / /sys/fs/cgroup rw,nosuid - cgroup2 cgroup2 rw,nsdelegate\n");
    write("proc/self/cgroup", "0::/system.slice/job.scope\n");
    write("sys/fs/cgroup/cpu.max", "max 100000\n");
    write("sys/fs/cgroup/system.slice/cpu.max", "300000 100000\n");
    write("sys/fs/cgroup/system.slice/job.scope/cpu.max", "max 100000\n");
    auto limit = cgroup_cpu_limit(root_);
    ASSERT_TRUE(limit);
    EXPECT_DOUBLE_EQ(limit->cpus, 3.0);
    EXPECT_EQ(limit->file, "/sys/fs/cgroup/system.slice/cpu.max");
    write("sys/fs/cgroup/system.slice/job.scope/cpu.max", "150000 100000\n");
    limit = cgroup_cpu_limit(root_);
    ASSERT_TRUE(limit);
    EXPECT_DOUBLE_EQ(limit->cpus, 1.5);
    EXPECT_EQ(limit->file, "/sys/fs/cgroup/system.slice/job.scope/cpu.max");
    write("sys/fs/cgroup/system.slice/cpu.max", "50000 100000\n");  // a parent tighter than its child
    limit = cgroup_cpu_limit(root_);
    ASSERT_TRUE(limit);
    EXPECT_DOUBLE_EQ(limit->cpus, 0.5);
    EXPECT_EQ(limit->file, "/sys/fs/cgroup/system.slice/cpu.max");
}

TEST_F(CgroupTree, V2WithoutAQuotaIsNone) {
    write("proc/self/mountinfo", "30 23 0:26 / /sys/fs/cgroup rw,nosuid - cgroup2 cgroup2 rw\n");
    write("proc/self/cgroup", "0::/user.slice\n");
    write("sys/fs/cgroup/user.slice/cpu.max", "max 100000\n");
    EXPECT_FALSE(cgroup_cpu_limit(root_));
}

// A container whose cgroup namespace shows its own cgroup as "/".
TEST_F(CgroupTree, V2InsideAContainer) {
    write("proc/self/mountinfo", "700 690 0:26 / /sys/fs/cgroup ro,nosuid - cgroup2 cgroup rw\n");
    write("proc/self/cgroup", "0::/\n");
    write("sys/fs/cgroup/cpu.max", "50000 100000\n");  // docker --cpus 0.5
    const auto limit = cgroup_cpu_limit(root_);
    ASSERT_TRUE(limit);
    EXPECT_DOUBLE_EQ(limit->cpus, 0.5);
}

// cgroup v1 (this project's own CI container, older Slurm and Docker hosts): the cpu controller
// mounted with cpuacct; a mount of a part of the hierarchy (the container's own folder).
TEST_F(CgroupTree, V1CfsQuota) {
    write("proc/self/mountinfo",
          "25 20 0:22 / /sys/fs/cgroup ro - tmpfs tmpfs ro\n"
          "32 25 0:29 /docker/abc /sys/fs/cgroup/cpu,cpuacct rw - cgroup cgroup rw,cpu,cpuacct\n"
          "33 25 0:30 /docker/abc /sys/fs/cgroup/memory rw - cgroup cgroup rw,memory\n");
    write("proc/self/cgroup", "5:memory:/docker/abc\n4:cpu,cpuacct:/docker/abc/task\n0::/\n");
    write("sys/fs/cgroup/cpu,cpuacct/cpu.cfs_quota_us", "-1\n");
    write("sys/fs/cgroup/cpu,cpuacct/cpu.cfs_period_us", "100000\n");
    write("sys/fs/cgroup/cpu,cpuacct/task/cpu.cfs_quota_us", "200000\n");
    write("sys/fs/cgroup/cpu,cpuacct/task/cpu.cfs_period_us", "100000\n");
    const auto limit = cgroup_cpu_limit(root_);
    ASSERT_TRUE(limit);
    EXPECT_DOUBLE_EQ(limit->cpus, 2.0);
    EXPECT_EQ(limit->file, "/sys/fs/cgroup/cpu,cpuacct/task/cpu.cfs_quota_us");
    write("sys/fs/cgroup/cpu,cpuacct/task/cpu.cfs_quota_us", "-1\n");
    EXPECT_FALSE(cgroup_cpu_limit(root_));
}

TEST_F(CgroupTree, NoCgroupFileSystemIsNoQuota) {
    write("proc/self/mountinfo", "21 27 0:20 / /proc rw,relatime - proc proc rw\n");
    write("proc/self/cgroup", "0::/\n");
    EXPECT_FALSE(cgroup_cpu_limit(root_));
    fs::remove_all(root_ / "proc");
    EXPECT_FALSE(cgroup_cpu_limit(root_));
}

TEST(CpuBudget, UsableIsTheAffinityBoundedByTheQuota) {
    cpu_set_t original;
    ASSERT_EQ(sched_getaffinity(0, sizeof original, &original), 0);
    EXPECT_EQ(affinity_cpus(), unsigned(CPU_COUNT(&original)));
    cpu_set_t one;
    CPU_ZERO(&one);
    for (int c = 0; c < CPU_SETSIZE; ++c)
        if (CPU_ISSET(c, &original)) {
            CPU_SET(c, &one);
            break;
        }
    ASSERT_EQ(sched_setaffinity(0, sizeof one, &one), 0);  // as `taskset -c N`
    EXPECT_EQ(affinity_cpus(), 1u);
    EXPECT_EQ(cpu_budget().usable, 1u);
    ASSERT_EQ(sched_setaffinity(0, sizeof original, &original), 0);
    EXPECT_EQ(lavapipe_threads(1), 1u);  // one thread, not llvmpipe's own 0 for one CPU
    EXPECT_EQ(lavapipe_threads(2), 2u);
    EXPECT_EQ(lavapipe_threads(16), 16u);
}

// The CLI gives lavapipe its budget unless LP_NUM_THREADS is set; the summary says which. No
// driver: the run fails with exit 5 after the budget is applied, and the summary records that too.
TEST(CpuBudget, RenderSetsLpNumThreadsFromTheAffinity) {
    const fs::path summary = fs::temp_directory_path() / ("lambert-budget-" + std::to_string(::getpid()) + ".json");
    const std::string args = "render --size 8x8 -o /nonexistent-folder/x.png --summary " + summary.string();
    auto r = test::run_lambert(args, "env -u LP_NUM_THREADS VK_DRIVER_FILES=/nonexistent.json taskset -c 0");
    EXPECT_EQ(r.exit_code, 5) << r.output;
    auto j = nlohmann::json::parse(std::ifstream(summary));
    EXPECT_EQ(j["cpus_usable"], 1);
    EXPECT_EQ(j["lp_num_threads"]["value"], "1");
    EXPECT_NE(j["lp_num_threads"]["from"].get<std::string>().find("1 CPU in the affinity mask"), std::string::npos) << j;
    EXPECT_EQ(j["exit_status"], 5);
    EXPECT_NE(j["error"].get<std::string>().find("no Vulkan driver"), std::string::npos) << j;
    r = test::run_lambert(args, "env LP_NUM_THREADS=3 VK_DRIVER_FILES=/nonexistent.json taskset -c 0");
    EXPECT_EQ(r.exit_code, 5) << r.output;
    j = nlohmann::json::parse(std::ifstream(summary));
    EXPECT_EQ(j["lp_num_threads"]["value"], "3");
    EXPECT_EQ(j["lp_num_threads"]["from"], "environment");
    fs::remove(summary);
}

}  // namespace
}  // namespace lambert
