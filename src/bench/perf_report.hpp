// perf.csv and perf.md for `bench perf`.
#pragma once

#include <filesystem>

#include "bench/perf_types.hpp"

namespace lambert::bench {

// Throw ImageFileError (image/png_io.hpp) naming the path when a file cannot be written.
void write_perf_csv(const std::filesystem::path& path, const PerfResult& result);
void write_perf_markdown(const std::filesystem::path& path, const PerfResult& result);

}  // namespace lambert::bench
