// The image-size rows of `bench perf` ("size" group): how the cost of a frame grows with its
// pixels. For each size from 320x180 to 7680x4320 (--quick: two tiny ones), the default scene's
// frame without readback, its readback (the frame with the copy to the host minus the frame
// without), and the 8-bit PNG encode of it (write_png, the path of `render -o`), each in ms and
// ns a pixel, beside the physical floor: a frame that only clears and copies the image to host
// memory, plus a memcpy of the copied image in host memory (what any consumer of the pixels
// pays once more). The cases alternate round by round, medians.
#pragma once

#include <cstdio>
#include <vector>

#include "bench/perf_types.hpp"

namespace lambert::vk { class Context; }

namespace lambert::bench {

// The sizes of the rows: 320x180, 640x360, 1280x720, 1920x1080, 3840x2160, 7680x4320; --quick:
// options.size and twice it. Sizes above the device's limits are left out (and reported skipped).
std::vector<Extent> size_row_extents(const PerfOptions& options);

void run_size_rows(const vk::Context& ctx, const PerfOptions& options, PerfResult& result, std::FILE* log);

}  // namespace lambert::bench
