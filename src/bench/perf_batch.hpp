// What a batch saves (`bench perf`, group "batch"; `--batch-only` runs only it): eight small scene
// files (four pipeline shapes, each twice) rendered at options.size by one `lambert render` of all
// eight (`-o '{model}.png'`, one device, each shape's pipeline built once) and by eight separate
// processes, alternating which goes first, options.runs rounds. Reported per file: the batch's
// and the separate runs' wall time and the saving, medians with their range over the rounds.
#pragma once

#include <cstdio>

#include "bench/perf_types.hpp"

namespace lambert::bench {

void run_batch_rows(const PerfOptions& options, PerfResult& result, std::FILE* log);

}  // namespace lambert::bench
