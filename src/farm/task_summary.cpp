#include "farm/task_summary.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"

namespace lambert {

std::string summary_json(const TaskSummary& s) {
    using json = nlohmann::ordered_json;
    uint32_t written = 0, skipped = 0, lost = 0;
    json frames = json::array();
    std::vector<FrameRecord> sorted = s.frames;
    std::stable_sort(sorted.begin(), sorted.end(), [](const FrameRecord& a, const FrameRecord& b) { return a.frame < b.frame; });
    for (const FrameRecord& f : sorted) {
        json row = {{"frame", f.frame}, {"file", f.file}};
        switch (f.status) {
        case FrameRecord::Status::written:
            ++written;
            row["status"] = "written";
            row["seconds"] = f.seconds;
            break;
        case FrameRecord::Status::skipped:
            ++skipped;
            row["status"] = "skipped";
            break;
        case FrameRecord::Status::lost:
            ++lost;
            row["status"] = "lost";
            break;
        }
        frames.push_back(std::move(row));
    }
    json out = {
        {"lambert_summary", 1},
        {"version", s.version},
        {"device", s.device.empty() ? json(nullptr) : json(s.device)},
        {"exit_status", s.exit_status},
        {"error", s.error.empty() ? json(nullptr) : json(s.error)},
        {"frames_total", s.frames_total},
        {"shard", s.shard ? json{{"index", s.shard->index}, {"count", s.shard->count}, {"from", s.shard_source}} : json(nullptr)},
        {"frames_selected", s.frames_selected},
        {"frames_written", written},
        {"frames_skipped", skipped},
        {"frames_lost", lost},
        {"cpus_usable", s.cpus_usable},
        {"lp_num_threads", {{"value", s.lp_num_threads}, {"from", s.lp_num_threads_from}}},
        {"startup_seconds", s.startup_seconds},
        {"seconds", s.seconds},
        {"started_unix", s.started_unix},
        {"finished_unix", s.finished_unix},
        {"cpu_seconds", s.cpu_seconds},
        {"frames", std::move(frames)},
    };
    // Invalid UTF-8 in a path (file names are bytes) is replaced rather than refused.
    return out.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

void write_summary(const std::filesystem::path& path, const TaskSummary& summary) {
    const std::string text = summary_json(summary);
    AtomicFile file(path);
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(file.fd(), text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw OutputFileError("cannot write " + path.string() + ": " + std::strerror(n < 0 ? errno : ENOSPC));
        done += std::size_t(n);
    }
    file.commit();
}

}  // namespace lambert
