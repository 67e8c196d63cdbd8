// The "prep" rows of `lambert bench perf`: how the cost of preparing a mesh grows with its size.
// For procedural spheres of 1k to 8M triangles (scene files the bench writes), OBJ files in the
// bunny's form (v + f, flat normals) and glb files (positions, normals, uint32 indices) the bench
// writes too, and glmark2's bunny.obj when installed: whole `lambert render FILE --timings`
// processes at options.size, options.runs of each (at most 3), alternating the cases, medians and ranges of
// parse + load, upload + pipeline, first frame, the one-shot total (wall) and the peak memory
// (VmHWM) over the `clear` scene's, each per triangle; and goal 2 of the cost-growth table,
// printed as met / not met with the measured figure (docs/performance.md#preparation).
#pragma once

#include <cstdio>

#include "bench/perf_types.hpp"

namespace lambert::bench {

void run_prep_rows(const PerfOptions& options, PerfResult& result, std::FILE* log);

}  // namespace lambert::bench
