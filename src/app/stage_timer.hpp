// StageTimer: `lambert render --timings`, a start-up breakdown. Each mark() records the time
// since the previous mark (or construction) under a name, and the process's peak memory so far
// (VmHWM); print() writes one line per stage and the total to a stream. Disabled timers record
// nothing and print nothing.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace lambert {

class StageTimer {
public:
    void enable() { enabled_ = true; last_ = start_ = std::chrono::steady_clock::now(); }
    void mark(std::string name) {
        if (!enabled_) return;
        const auto now = std::chrono::steady_clock::now();
        // VmHWM is the larger of the kernel's high-water mark, which it raises lazily (when
        // memory is unmapped, not on every fault), and the current RSS, whose counters are kept
        // per thread (before Linux 6.2) or per CPU and read approximately: a reading can dip a
        // little below an earlier one (0.1 MB seen under ASan). The peak so far is the largest
        // reading seen.
        high_ = std::max(high_, peak_mb());
        stages_.push_back({std::move(name), std::chrono::duration<double, std::milli>(now - last_).count(), high_});
        last_ = now;
    }
    // A part of the stage marked last, measured by its owner: printed indented below it, not
    // counted in the total.
    void detail(std::string name, double ms) {
        if (!enabled_) return;
        stages_.push_back({"  " + std::move(name), ms, -1.0});
    }
    void print(std::FILE* out) const {
        if (!enabled_) return;
        for (const Stage& s : stages_) {
            if (s.peak_mb < 0.0) std::fprintf(out, "timings: %-28s %8.1f ms\n", s.name.c_str(), s.ms);
            else std::fprintf(out, "timings: %-28s %8.1f ms  peak %7.1f MB\n", s.name.c_str(), s.ms, s.peak_mb);
        }
        std::fprintf(out, "timings: %-28s %8.1f ms\n", "total (after main)",
                     std::chrono::duration<double, std::milli>(last_ - start_).count());
    }

    // The process's peak resident memory so far: VmHWM of /proc/self/status / 1024 (MiB, the
    // "MB" of bench perf's rows); 0 where it cannot be read.
    static double peak_mb() {
        std::FILE* f = std::fopen("/proc/self/status", "r");
        if (!f) return 0.0;
        char line[256];
        double kb = 0.0;
        while (std::fgets(line, sizeof line, f))
            if (std::strncmp(line, "VmHWM:", 6) == 0) kb = std::strtod(line + 6, nullptr);
        std::fclose(f);
        return kb / 1024.0;
    }

private:
    struct Stage {
        std::string name;
        double ms = 0.0;
        double peak_mb = -1.0;  // VmHWM at the mark; < 0 for a detail row
    };
    bool enabled_ = false;
    std::chrono::steady_clock::time_point start_, last_;
    double high_ = 0.0;  // the largest peak_mb() read so far
    std::vector<Stage> stages_;
};

}  // namespace lambert
