// `render`'s options for running as one task of a render farm (docs/farm.md): --frame-range,
// --shard, --shard-count, --skip-existing and --summary; the frames a task takes up, the CPU
// budget it gives lavapipe, and its summary file.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "farm/task_summary.hpp"
#include "render/output_name.hpp"

namespace CLI { class App; }

namespace lambert {

struct FarmArgs {
    std::string frame_range;    // empty: every frame of --frames
    std::string shard;          // "I/N", "env", or empty
    uint32_t shard_count = 0;   // --shard-count (with --shard env and JOB_COMPLETION_INDEX); 0: not given
    bool skip_existing = false;
    std::string summary;        // --summary FILE.json; empty: none
};

void add_farm_options(CLI::App& cmd, FarmArgs& args);

// Runs `render` as a task: with --summary, through run_reporting_errors, then writes the summary
// with the exit status (a summary that cannot be written turns exit 0 into 4). Without it, just
// runs `render`. Either way it starts the task's clock (task_seconds).
int run_task(const FarmArgs& args, TaskSummary& summary, const std::function<int()>& render);

// Seconds since run_task started.
double task_seconds();

// Gives lavapipe this process's CPU budget (farm/cpu_budget.hpp) as LP_NUM_THREADS, unless the
// environment already sets it; records both in `summary`. Call before the first Vulkan instance.
void apply_cpu_budget(TaskSummary& summary);

// The --explain line of the CPU budget.
std::string cpu_budget_line(const TaskSummary& summary);

// The frames this task renders, ascending: --frame-range (default: all of `frames`), then its
// --shard, less the frames whose file exists with --skip-existing (recorded in `summary` as
// skipped). Throws FarmUsageError (exit 2) for a bad option or shard environment, and
// ImageFileError (exit 4) for a --summary whose folder does not exist.
std::vector<uint32_t> plan_task(const FarmArgs& args, uint32_t frames, const OutputName& names, const std::string& model,
                                TaskSummary& summary);

}  // namespace lambert
