// Reading back the CSV that `lambert bench accuracy` writes (bench/accuracy_report.hpp's
// write_csv), for `bench accuracy --plot-from FILE`: redraw the plot of an earlier run without
// rendering again.
#pragma once

#include <filesystem>

#include "bench/accuracy_run.hpp"

namespace lambert::bench {

// The rows of `path` as write_csv wrote them (columns found by their header names, so columns
// added later are ignored). The result's device is "as read from FILE"; frames from the column.
// Throws std::runtime_error naming the file, the line and the column for anything it cannot
// read: a missing column, a number that is not one, an unknown shading or normal method.
BenchResult read_csv(const std::filesystem::path& path);

}  // namespace lambert::bench
