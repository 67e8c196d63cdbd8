#include "farm/cpu_budget.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include <sched.h>
#include <unistd.h>

namespace lambert {
namespace {

namespace fs = std::filesystem;

std::optional<std::string> first_line(const fs::path& p) {
    std::ifstream f(p);
    std::string line;
    if (!f || !std::getline(f, line)) return std::nullopt;
    return line;
}

std::optional<double> number(const std::string& text) {
    try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used != text.size() || !std::isfinite(v)) return std::nullopt;
        return v;
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

// One cgroup folder's quota in CPUs, or nullopt for none ("max", -1) or an unreadable file.
std::optional<double> quota_in(const fs::path& dir, bool v2) {
    if (v2) {
        const auto line = first_line(dir / "cpu.max");  // "max 100000" or "150000 100000"
        if (!line) return std::nullopt;
        std::istringstream in(*line);
        std::string quota, period;
        in >> quota >> period;
        const auto q = number(quota), p = number(period);
        if (!q || !p || *q <= 0 || *p <= 0) return std::nullopt;
        return *q / *p;
    }
    const auto quota = first_line(dir / "cpu.cfs_quota_us"), period = first_line(dir / "cpu.cfs_period_us");
    if (!quota || !period) return std::nullopt;
    const auto q = number(*quota), p = number(*period);
    if (!q || !p || *q <= 0 || *p <= 0) return std::nullopt;  // -1: no quota
    return *q / *p;
}

struct Mount {
    std::string root;   // the folder of the hierarchy mounted there (field 4 of mountinfo)
    std::string point;  // where (field 5)
    bool v2 = false;
};

// The cgroup2 mount, or the v1 mount that carries the cpu controller.
std::optional<Mount> cgroup_mount(const fs::path& mountinfo, bool v2) {
    std::ifstream f(mountinfo);
    std::string line;
    while (std::getline(f, line)) {
        const std::size_t sep = line.find(" - ");
        if (sep == std::string::npos) continue;
        std::istringstream head(line.substr(0, sep)), tail(line.substr(sep + 3));
        std::string id, parent, dev, root, point, type, source, options;
        head >> id >> parent >> dev >> root >> point;
        tail >> type >> source >> options;
        if (v2 && type == "cgroup2") return Mount{root, point, true};
        if (!v2 && type == "cgroup") {
            std::istringstream opts(options);
            for (std::string o; std::getline(opts, o, ',');)
                if (o == "cpu") return Mount{root, point, false};
        }
    }
    return std::nullopt;
}

// The process's cgroup path in the v2 hierarchy ("0::/path") or the v1 cpu hierarchy
// ("4:cpu,cpuacct:/path").
std::optional<std::string> cgroup_path(const fs::path& proc_cgroup, bool v2) {
    std::ifstream f(proc_cgroup);
    std::string line;
    while (std::getline(f, line)) {
        const std::size_t a = line.find(':'), b = a == std::string::npos ? a : line.find(':', a + 1);
        if (b == std::string::npos) continue;
        const std::string controllers = line.substr(a + 1, b - a - 1), path = line.substr(b + 1);
        if (v2 && line.compare(0, a, "0") == 0 && controllers.empty()) return path;
        if (!v2) {
            std::istringstream c(controllers);
            for (std::string name; std::getline(c, name, ',');)
                if (name == "cpu") return path;
        }
    }
    return std::nullopt;
}

// Joins an absolute path under the test root.
fs::path under(const fs::path& root, const std::string& absolute) {
    return root / fs::path(absolute).relative_path();
}

}  // namespace

std::optional<CgroupLimit> cgroup_cpu_limit(const fs::path& root) {
    std::optional<CgroupLimit> best;
    for (const bool v2 : {true, false}) {
        const auto mount = cgroup_mount(root / "proc/self/mountinfo", v2);
        const auto path = cgroup_path(root / "proc/self/cgroup", v2);
        if (!mount || !path) continue;
        // The path is seen from the hierarchy's root; the mount may show only a part of it (a
        // container's), in which case the part above the mount's root is not visible here.
        std::string inside = *path;
        if (mount->root != "/" && inside.compare(0, mount->root.size(), mount->root) == 0) inside.erase(0, mount->root.size());
        const fs::path top = under(root, mount->point).lexically_normal();
        const fs::path rel = fs::path(inside).relative_path();
        fs::path dir = rel.empty() ? top : (top / rel).lexically_normal();
        for (;;) {  // the cgroup's folder, then each parent up to the mount point
            if (const auto cpus = quota_in(dir, v2); cpus && (!best || *cpus < best->cpus))
                best = CgroupLimit{*cpus, (fs::path("/") / dir.lexically_relative(root)).string() + (v2 ? "/cpu.max" : "/cpu.cfs_quota_us")};
            if (dir == top) break;
            const fs::path up = dir.parent_path();
            if (up == dir || up.string().size() < top.string().size()) break;
            dir = up;
        }
    }
    return best;
}

unsigned affinity_cpus() {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
    const long online = sysconf(_SC_NPROCESSORS_ONLN);
    return online > 0 ? unsigned(online) : 1u;
}

CpuBudget cpu_budget(const fs::path& root) {
    CpuBudget b;
    b.affinity = affinity_cpus();
    b.quota = cgroup_cpu_limit(root);
    b.usable = b.affinity;
    if (b.quota) b.usable = std::min(b.usable, std::max(1u, unsigned(std::floor(b.quota->cpus))));
    return b;
}

unsigned lavapipe_threads(unsigned usable_cpus) { return std::max(1u, usable_cpus); }

}  // namespace lambert
