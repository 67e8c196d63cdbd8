#include "app/farm_options.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <sys/resource.h>

#include <CLI/CLI.hpp>

#include "app/build_info.hpp"
#include "app/error_exit.hpp"
#include "app/exit_codes.hpp"
#include "farm/cpu_budget.hpp"
#include "farm/frame_selection.hpp"
#include "image/png_io.hpp"
#include "io/atomic_file.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;

std::chrono::steady_clock::time_point g_start = std::chrono::steady_clock::now();

double unix_now() { return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count(); }

double process_cpu_seconds() {
    rusage u{};
    ::getrusage(RUSAGE_SELF, &u);
    const auto s = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
    return s(u.ru_utime) + s(u.ru_stime);
}

std::string version_text() {
    std::string v(build_info::version());
    if (!build_info::git_describe().empty()) v += " (git " + std::string(build_info::git_describe()) + ")";
    return v;
}

}  // namespace

void add_farm_options(CLI::App& cmd, FarmArgs& a) {
    cmd.add_option("--frame-range", a.frame_range,
                   "Render only these frames of the --frames N turntable: 0-99, 0-99:4, 3,5,10-20 (absolute frame numbers)");
    cmd.add_option("--shard", a.shard,
                   "Render shard I of N (I/N, from 0) of the frames, contiguous; 'env': I and N from SLURM_ARRAY_TASK_* "
                   "or JOB_COMPLETION_INDEX");
    cmd.add_option("--shard-count", a.shard_count, "The shard count N for --shard env with JOB_COMPLETION_INDEX (a Kubernetes Indexed Job)")
        ->check(CLI::Range(1u, 1000000u));
    cmd.add_flag("--skip-existing", a.skip_existing, "Do not render frames whose output file exists (resume a requeued task)");
    cmd.add_option("--summary", a.summary, "Write a JSON summary of the task (frames written and skipped, times, exit status)");
}

double task_seconds() { return std::chrono::duration<double>(std::chrono::steady_clock::now() - g_start).count(); }

int run_task(const FarmArgs& args, TaskSummary& summary, const std::function<int()>& render) {
    g_start = std::chrono::steady_clock::now();
    summary.started_unix = unix_now();
    if (args.summary.empty()) return render();
    summary.version = version_text();
    int code = run_reporting_errors(render, &summary.error);
    summary.exit_status = code;
    if (code != kExitOk)  // a frame handed to the writer is on disk exactly when its file exists (atomic writes)
        for (FrameRecord& f : summary.frames) {
            std::error_code ec;
            if (f.status == FrameRecord::Status::written && !fs::exists(f.file, ec)) f.status = FrameRecord::Status::lost;
        }
    summary.seconds = task_seconds();
    summary.finished_unix = unix_now();
    summary.cpu_seconds = process_cpu_seconds();
    try {
        write_summary(args.summary, summary);
    } catch (const OutputFileError& e) {
        std::fprintf(stderr, "lambert: --summary: %s\n", e.what());
        if (code == kExitOk) code = kExitOutput;
    }
    return code;
}

void apply_cpu_budget(TaskSummary& summary) {
    const CpuBudget budget = cpu_budget();
    summary.cpus_usable = budget.usable;
    if (const char* set = std::getenv("LP_NUM_THREADS"); set != nullptr) {
        summary.lp_num_threads = set;
        summary.lp_num_threads_from = "environment";
        return;
    }
    summary.lp_num_threads = std::to_string(lavapipe_threads(budget.usable));
    const auto cpus = [](double n, const std::string& text) { return text + (n == 1.0 ? " CPU" : " CPUs"); };
    summary.lp_num_threads_from = "lambert: " + cpus(budget.affinity, std::to_string(budget.affinity)) + " in the affinity mask, " +
                                  (budget.quota ? "quota " + cpus(budget.quota->cpus, std::to_string(budget.quota->cpus).substr(0, 4)) +
                                                      " in " + budget.quota->file
                                                : std::string("no cgroup quota"));
    ::setenv("LP_NUM_THREADS", summary.lp_num_threads.c_str(), 1);
}

std::string cpu_budget_line(const TaskSummary& s) {
    return "CPUs usable: " + std::to_string(s.cpus_usable) + "; LP_NUM_THREADS=" + s.lp_num_threads + " (" +
           (s.lp_num_threads_from == "environment" ? std::string("set in the environment") : s.lp_num_threads_from) + ")";
}

std::vector<uint32_t> plan_task(const FarmArgs& args, uint32_t frames, const OutputName& names, const std::string& model,
                                TaskSummary& summary) {
    summary.frames_total = frames;
    std::vector<uint32_t> list;
    if (args.frame_range.empty()) {
        for (uint32_t k = 0; k < frames; ++k) list.push_back(k);
    } else {
        list = parse_frame_range(args.frame_range, frames);
    }
    if (args.shard_count != 0 && args.shard != "env")
        throw FarmUsageError("--shard-count is only for --shard env (with JOB_COMPLETION_INDEX)");
    if (args.shard == "env") {
        const ShardFromEnvironment from = shard_from_environment(
            [](const char* name) { return std::getenv(name); },
            args.shard_count != 0 ? std::optional<uint32_t>(args.shard_count) : std::nullopt);
        summary.shard = from.shard;
        summary.shard_source = from.source;
    } else if (!args.shard.empty()) {
        summary.shard = parse_shard(args.shard);
        summary.shard_source = "--shard " + args.shard;
    }
    if (summary.shard) list = shard_items(list, *summary.shard);
    summary.frames_selected = static_cast<uint32_t>(list.size());
    if (!args.summary.empty()) {
        const fs::path folder = fs::path(args.summary).parent_path();
        std::error_code ec;
        if (!folder.empty() && !fs::is_directory(folder, ec))
            throw ImageFileError("cannot write --summary " + args.summary + ": its folder does not exist");
    }
    if (!args.skip_existing) return list;
    std::vector<uint32_t> render;
    for (const uint32_t k : list) {
        const fs::path file = names.path(k, frames, model);
        std::error_code ec;
        // A frame's file appears only whole (atomic writes), so an existing one is a finished frame.
        if (fs::is_regular_file(file, ec))
            summary.frames.push_back({k, file.string(), FrameRecord::Status::skipped, 0.0});
        else
            render.push_back(k);
    }
    return render;
}

}  // namespace lambert
