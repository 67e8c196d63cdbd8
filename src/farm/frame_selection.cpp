#include "farm/frame_selection.hpp"

#include <algorithm>
#include <charconv>

namespace lambert {
namespace {

// A decimal number of at most 32 bits, nothing else.
std::optional<uint32_t> number(std::string_view text) {
    if (text.empty() || text.size() > 10 || !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return std::nullopt;
    uint64_t value = 0;
    std::from_chars(text.data(), text.data() + text.size(), value);
    if (value > UINT32_MAX) return std::nullopt;
    return uint32_t(value);
}

[[noreturn]] void range_error(std::string_view spec, std::string_view item, const std::string& why) {
    throw FarmUsageError("--frame-range '" + std::string(spec) + "': '" + std::string(item) + "': " + why);
}

}  // namespace

std::vector<uint32_t> parse_frame_range(std::string_view spec, uint32_t frames) {
    if (spec.empty()) throw FarmUsageError("--frame-range: empty (write e.g. 0-99, 0-99:4 or 3,5,10-20)");
    std::vector<bool> chosen(frames, false);
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = spec.find(',', start);
        const std::string_view item = spec.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
        const std::size_t dash = item.find('-');
        const std::size_t colon = item.find(':');
        const std::string_view first_text = item.substr(0, std::min(dash, colon));
        std::optional<uint32_t> first = number(first_text), last = first, step = 1u;
        if (dash != std::string_view::npos) {
            const std::string_view rest = item.substr(dash + 1);
            const std::size_t c = rest.find(':');
            last = number(rest.substr(0, c));
            if (c != std::string_view::npos) step = number(rest.substr(c + 1));
        } else if (colon != std::string_view::npos) {
            range_error(spec, item, "a step needs a range, as in 0-99:4");
        }
        if (!first || !last || !step)
            range_error(spec, item, "not a frame F, a range A-B or a range with a step A-B:S (decimal numbers)");
        if (*step == 0) range_error(spec, item, "the step must be at least 1");
        if (*last < *first) range_error(spec, item, "the range ends before it starts");
        if (*last >= frames)
            range_error(spec, item,
                        "frame " + std::to_string(*last) + " is past the last frame of --frames " + std::to_string(frames) +
                            " (" + std::to_string(frames - 1) + "); --frames is the turntable's total count");
        for (uint64_t f = *first; f <= *last; f += *step) chosen[f] = true;
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    std::vector<uint32_t> out;
    for (uint32_t f = 0; f < frames; ++f)
        if (chosen[f]) out.push_back(f);
    return out;
}

Shard parse_shard(std::string_view text) {
    const std::size_t slash = text.find('/');
    const auto index = slash == std::string_view::npos ? std::nullopt : number(text.substr(0, slash));
    const auto count = slash == std::string_view::npos ? std::nullopt : number(text.substr(slash + 1));
    if (!index || !count)
        throw FarmUsageError("--shard '" + std::string(text) + "': not I/N (shard I of N, from 0) or env");
    if (*count == 0 || *index >= *count)
        throw FarmUsageError("--shard '" + std::string(text) + "': the index must be below the count, from 0 to " +
                             (*count == 0 ? std::string("N - 1 with N >= 1") : std::to_string(*count - 1)));
    return {*index, *count};
}

std::pair<std::size_t, std::size_t> shard_bounds(std::size_t items, Shard shard) {
    const std::size_t q = items / shard.count, r = items % shard.count;
    const auto first_of = [&](std::size_t i) { return i * q + std::min(i, r); };
    return {first_of(shard.index), first_of(std::size_t(shard.index) + 1)};
}

namespace {

// The value of a variable that must be set and be a number.
uint32_t required(const Environment& env, const char* name, std::string& source) {
    const char* value = env(name);
    if (value == nullptr) throw FarmUsageError(std::string("--shard env: ") + name + " is not set");
    const auto n = number(value);
    if (!n) throw FarmUsageError(std::string("--shard env: ") + name + "='" + value + "' is not a whole number");
    source += (source.empty() ? "" : ", ") + std::string(name) + "=" + value;
    return *n;
}

}  // namespace

ShardFromEnvironment shard_from_environment(const Environment& env, std::optional<uint32_t> shard_count) {
    const bool slurm = env("SLURM_ARRAY_TASK_ID") != nullptr;
    const bool kubernetes = env("JOB_COMPLETION_INDEX") != nullptr;
    if (slurm && kubernetes)
        throw FarmUsageError("--shard env: both SLURM_ARRAY_TASK_ID and JOB_COMPLETION_INDEX are set; unset the one that "
                             "does not belong to this task's scheduler");
    ShardFromEnvironment out;
    if (kubernetes) {
        const uint32_t index = required(env, "JOB_COMPLETION_INDEX", out.source);
        if (!shard_count)
            throw FarmUsageError("--shard env: JOB_COMPLETION_INDEX is set (a Kubernetes Indexed Job) but --shard-count is not; "
                                 "give the Job's completions, e.g. --shard-count 4");
        if (index >= *shard_count)
            throw FarmUsageError("--shard env: JOB_COMPLETION_INDEX=" + std::to_string(index) + " is not below --shard-count " +
                                 std::to_string(*shard_count));
        out.shard = {index, *shard_count};
        return out;
    }
    if (!slurm)
        throw FarmUsageError("--shard env: neither SLURM_ARRAY_TASK_ID (a Slurm job array) nor JOB_COMPLETION_INDEX "
                             "(a Kubernetes Indexed Job) is set; give --shard I/N instead");
    const uint32_t id = required(env, "SLURM_ARRAY_TASK_ID", out.source);
    const uint32_t min = required(env, "SLURM_ARRAY_TASK_MIN", out.source);
    const uint32_t count = required(env, "SLURM_ARRAY_TASK_COUNT", out.source);
    const uint32_t step = env("SLURM_ARRAY_TASK_STEP") != nullptr ? required(env, "SLURM_ARRAY_TASK_STEP", out.source) : 1u;
    if (count == 0) throw FarmUsageError("--shard env: SLURM_ARRAY_TASK_COUNT=0");
    if (step == 0) throw FarmUsageError("--shard env: SLURM_ARRAY_TASK_STEP=0");
    if (env("SLURM_ARRAY_TASK_MAX") != nullptr) {
        const uint32_t max = required(env, "SLURM_ARRAY_TASK_MAX", out.source);
        if (uint64_t(min) + uint64_t(count - 1) * step != max)
            throw FarmUsageError("--shard env: inconsistent: " + out.source +
                                 ": the array is not the range MIN-MAX:STEP with COUNT tasks; submit it as --array=0-" +
                                 std::to_string(count - 1) + " (or A-B:S)");
    }
    if (id < min || (id - min) % step != 0 || (id - min) / step >= count)
        throw FarmUsageError("--shard env: inconsistent: " + out.source + ": SLURM_ARRAY_TASK_ID is not one of the array's " +
                             std::to_string(count) + " tasks");
    if (shard_count && *shard_count != count)
        throw FarmUsageError("--shard env: --shard-count " + std::to_string(*shard_count) + " disagrees with SLURM_ARRAY_TASK_COUNT=" +
                             std::to_string(count));
    out.shard = {(id - min) / step, count};
    return out;
}

}  // namespace lambert
