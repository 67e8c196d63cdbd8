// Which frames (or inputs) one task of a render farm takes (docs/farm.md): a frame range in the
// Blender / Flamenco syntax, and shards, N disjoint contiguous chunks of a list, whose index and
// count come from the command line or from the scheduler's environment (Slurm job arrays,
// Kubernetes Indexed Jobs).
//
// Every function throws FarmUsageError, whose what() names the option or variable and says
// what is wrong; `render` turns it into exit 2.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lambert {

class FarmUsageError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// "0-99", "0-99:4", "3,5,10-20": comma-separated items, each a frame F, a range A-B (both
// included, A <= B) or a range with a step A-B:S (A, A+S, ... up to B; S >= 1). Numbers are
// decimal; no spaces. Every frame must be below `frames` (the turntable's total count, which
// fixes each frame's angle). Returns the frames ascending, each once.
std::vector<uint32_t> parse_frame_range(std::string_view spec, uint32_t frames);

// Shard `index` of `count` (0 <= index < count).
struct Shard {
    uint32_t index = 0;
    uint32_t count = 1;
};

// "I/N" with 0 <= I < N, both decimal.
Shard parse_shard(std::string_view text);

// The half-open range [first, last) of the items of `shard` when `items` items are cut into
// shard.count contiguous chunks in order: with q = items / count and r = items % count, the first
// r shards take q + 1 items and the others q (first = index * q + min(index, r)). Every item is
// in one shard; with more shards than items the last ones are empty. The frames of --shard and, for a batch, its input files.
std::pair<std::size_t, std::size_t> shard_bounds(std::size_t items, Shard shard);

// The elements of `items` that shard takes.
template <class T>
std::vector<T> shard_items(const std::vector<T>& items, Shard shard) {
    const auto [first, last] = shard_bounds(items.size(), shard);
    return std::vector<T>(items.begin() + std::ptrdiff_t(first), items.begin() + std::ptrdiff_t(last));
}

// The environment, as getenv: nullptr for an unset variable.
using Environment = std::function<const char*(const char*)>;

struct ShardFromEnvironment {
    Shard shard;
    std::string source;  // e.g. "SLURM_ARRAY_TASK_ID=5, SLURM_ARRAY_TASK_MIN=4, SLURM_ARRAY_TASK_COUNT=4"
};

// --shard env. A Slurm job array: index = (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN) /
// SLURM_ARRAY_TASK_STEP (step 1 when unset), count = SLURM_ARRAY_TASK_COUNT; the array must be
// a range (MIN + (COUNT - 1) * STEP = SLURM_ARRAY_TASK_MAX when that is set). A Kubernetes
// Indexed Job: index = JOB_COMPLETION_INDEX, count = `shard_count` (--shard-count, required).
// `shard_count`, when given with Slurm, must equal SLURM_ARRAY_TASK_COUNT. Neither scheduler's
// variable, both, a missing or non-numeric companion, or an index outside the count is a
// FarmUsageError naming the variable.
ShardFromEnvironment shard_from_environment(const Environment& env, std::optional<uint32_t> shard_count);

}  // namespace lambert
