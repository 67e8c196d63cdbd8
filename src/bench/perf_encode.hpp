// The cost of writing one frame in each output format (`bench perf`, group "encode"): the default
// scene rendered once into the float target and once into the 8-bit one at options.size, then
// written round-robin as 8-bit PNG (the baseline), 16-bit PNG, OpenEXR half and OpenEXR float
// through write_image (the path of `lambert render -o`), each timed on the wall clock including
// the atomic file write (and its fsync), and on the process's CPU clock (the encoding alone).
// options.term_rounds rounds (at least 3); the median ratio to PNG and its range.
#pragma once

#include <cstdio>

#include "bench/perf_types.hpp"

namespace lambert::vk { class Context; }

namespace lambert::bench {

void run_encode_rows(const vk::Context& ctx, const PerfOptions& options, PerfResult& result, std::FILE* log);

}  // namespace lambert::bench
