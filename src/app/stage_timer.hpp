// StageTimer: `lambert render --timings`, a start-up breakdown. Each mark() records the time
// since the previous mark (or construction) under a name; print() writes one line per stage
// and the total to a stream. Disabled timers record nothing and print nothing.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace lambert {

class StageTimer {
public:
    void enable() { enabled_ = true; last_ = start_ = std::chrono::steady_clock::now(); }
    void mark(std::string name) {
        if (!enabled_) return;
        const auto now = std::chrono::steady_clock::now();
        stages_.emplace_back(std::move(name), std::chrono::duration<double, std::milli>(now - last_).count());
        last_ = now;
    }
    // A part of the stage marked last, measured by its owner: printed indented below it, not
    // counted in the total.
    void detail(std::string name, double ms) {
        if (!enabled_) return;
        stages_.emplace_back("  " + std::move(name), ms);
    }
    void print(std::FILE* out) const {
        if (!enabled_) return;
        for (const auto& [name, ms] : stages_) std::fprintf(out, "timings: %-28s %8.1f ms\n", name.c_str(), ms);
        std::fprintf(out, "timings: %-28s %8.1f ms\n", "total (after main)",
                     std::chrono::duration<double, std::milli>(last_ - start_).count());
    }

private:
    bool enabled_ = false;
    std::chrono::steady_clock::time_point start_, last_;
    std::vector<std::pair<std::string, double>> stages_;
};

}  // namespace lambert
