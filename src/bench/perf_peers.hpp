// Whole-process rows of `bench perf`: one-shot `lambert render` of a model against `f3d
// --output` of the same file, glmark2's phong bunny against lambert's bunny-class frame, and the
// peak memory of the one-shot render. Peers that are not installed are skipped with a reason;
// --quick skips them all.
#pragma once

#include <cstdio>

#include "bench/perf_types.hpp"

namespace lambert::bench {

// Needs the "bunny" row of run_frame_rows in `result` for the glmark2 comparison.
void run_peer_rows(const PerfOptions& options, PerfResult& result, std::FILE* log);

}  // namespace lambert::bench
