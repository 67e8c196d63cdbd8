// How many CPUs this process may really use: its affinity mask (sched_getaffinity, what taskset,
// Slurm's cpusets and Kubernetes' static CPU manager set) and the CPU quota of its cgroup (cgroup
// v2 cpu.max, or v1 cpu.cfs_quota_us / cpu.cfs_period_us, the tightest along the path to the
// hierarchy's root; what `docker --cpus`, Kubernetes CPU limits and systemd's CPUQuota set).
// lavapipe sizes its rasterizer pool from the CPUs it sees, which a quota does not hide;
// `render` gives it this budget through LP_NUM_THREADS (docs/farm.md#cpu-budget).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace lambert {

struct CgroupLimit {
    double cpus = 0.0;   // quota / period
    std::string file;    // the file that set it, e.g. "/sys/fs/cgroup/job/cpu.max"
};

// The tightest CPU quota of this process's cgroups, read under `root` ("/" on a real system; a
// test passes a folder holding proc/self/cgroup, proc/self/mountinfo and the cgroup files under
// the mount points named there). nullopt: no quota (or no cgroup file system to read).
std::optional<CgroupLimit> cgroup_cpu_limit(const std::filesystem::path& root = "/");

// CPUs in this process's affinity mask (at least 1).
unsigned affinity_cpus();

struct CpuBudget {
    unsigned affinity = 1;
    std::optional<CgroupLimit> quota;
    unsigned usable = 1;  // min(affinity, floor(quota)), at least 1
};

CpuBudget cpu_budget(const std::filesystem::path& root = "/");

// The budget as lavapipe's thread count: one rasterizer thread per usable CPU, and one for a
// single CPU too. (llvmpipe itself picks none for one CPU, drawing on its queue thread; measured
// here that costs about a fifth more CPU time a frame than one thread, docs/farm.md#cpu-budget.)
unsigned lavapipe_threads(unsigned usable_cpus);

}  // namespace lambert
