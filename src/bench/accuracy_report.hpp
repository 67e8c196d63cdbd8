// The outputs of `lambert bench accuracy`: a CSV with one row per (scene, size, configuration),
// and a markdown report (machine, method, the table, the cheapest configurations within 1 LSB).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "bench/accuracy_run.hpp"

namespace lambert::bench {

// The CSV's header line, without the newline: the column names in order.
std::string csv_header();

// Writes `path` (the CSV) / the markdown report. Throws std::runtime_error naming the path
// when the file cannot be written.
void write_csv(const std::filesystem::path& path, const BenchResult& result);
void write_markdown(const std::filesystem::path& path, const BenchResult& result, const std::string& plot_note);

// The fastest row of `scene` at `size` whose interior error is at most 1 (8-bit units) on
// every interior pixel; nullopt when none is.
std::optional<Row> cheapest_within_1_lsb(const BenchResult& result, const std::string& scene, Extent size);

// "frag (d) 128 seg 4x"-style short label of a configuration, used in tables and the plot.
std::string label(const Config& config);

}  // namespace lambert::bench
