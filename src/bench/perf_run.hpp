// `lambert bench perf`: runs every part in order (load first, before Vulkan exists; then the
// frames and capture on one Context; then whole processes) and writes perf.csv and perf.md.
#pragma once

#include <cstdio>

#include "bench/perf_types.hpp"

namespace lambert::bench {

// Throws like its parts: vk errors, std::invalid_argument for a size the device cannot render,
// std::runtime_error for an output that cannot be written. Returns the validation message count.
uint32_t run_perf_bench(const PerfOptions& options, PerfResult& result, std::FILE* log);

}  // namespace lambert::bench
