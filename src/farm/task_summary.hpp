// The machine-readable summary of one render task (`render --summary FILE.json`), for a farm's
// dashboard: what the task was asked to do, what it wrote and skipped, how long each frame took,
// how it ended. The format is documented in docs/farm.md#the-summary; "lambert_summary" is its
// version, raised when a field changes meaning.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "farm/frame_selection.hpp"

namespace lambert {

struct FrameRecord {
    enum class Status { written, skipped, lost };  // lost: rendered, but the run failed before its file appeared
    uint32_t frame = 0;       // absolute frame number
    std::string file;
    Status status = Status::written;
    double seconds = 0.0;     // written: wall time since the previous frame was handed to the writer
};

struct TaskSummary {
    std::string version;      // lambert's version (and git describe)
    std::string device;       // empty: no device was opened (nothing to render)
    int exit_status = 0;
    std::string error;        // the message of a failed run
    uint32_t frames_total = 1;            // --frames: the turntable's count
    std::optional<Shard> shard;
    std::string shard_source;             // "--shard 1/4", or the variables of --shard env
    uint32_t frames_selected = 0;         // after --frame-range and --shard
    std::vector<FrameRecord> frames;      // any order; the file lists them by frame number
    unsigned cpus_usable = 0;
    std::string lp_num_threads;           // the value lavapipe was given
    std::string lp_num_threads_from;      // "lambert" (from the CPU budget) or "environment"
    double startup_seconds = 0.0;         // from the start of the task to its first frame's start
    double seconds = 0.0;                 // the whole task, to the writing of the summary
    double started_unix = 0.0;            // wall clock (seconds since 1970) at the start and the end
    double finished_unix = 0.0;
    double cpu_seconds = 0.0;             // user + system time of every thread of the process
};

std::string summary_json(const TaskSummary& summary);

// Written like the frames: whole or not at all. Throws OutputFileError.
void write_summary(const std::filesystem::path& path, const TaskSummary& summary);

}  // namespace lambert
