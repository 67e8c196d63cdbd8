// The "goal" rows of `bench perf`: capture and start-up goals judged from the rows the run
// measured (each ratio taken within this run), met or not met. The goals:
//   capture, CPU bound: render --frames N >= 0.95 x (cores available / (render + encode CPU ms a frame))
//   capture, render-only: render --frames N >= 0.9 x render-only
//   one-shot: Box.glb at the run's size <= 0.12 x f3d --output of it (not judged without f3d)
//   first frame: the one-shot's first frame (incl. readback) <= 3 x the clear + readback floor
// A goal whose rows are missing (skipped, --quick without peers) is reported as not measured.
#pragma once

#include <cstdio>

#include "bench/perf_types.hpp"

namespace lambert::bench {

void add_goal_rows(const PerfOptions& options, PerfResult& result, std::FILE* log);

}  // namespace lambert::bench
