#include "bench/perf_report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "image/png_io.hpp"
#include <string>

namespace lambert::bench {
namespace {

std::string num(double v) {
    if (!std::isfinite(v)) return "";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    return buf;
}

std::string csv_cell(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::ofstream open(const std::filesystem::path& path) {
    std::ofstream f(path);
    if (!f) throw ImageFileError("cannot write " + path.string());
    return f;
}

}  // namespace

void write_perf_csv(const std::filesystem::path& path, const PerfResult& r) {
    std::ofstream f = open(path);
    f << "group,case,value,unit,baseline,baseline_value,ratio,note\n";
    for (const PerfRow& row : r.rows)
        f << csv_cell(row.group) << ',' << csv_cell(row.name) << ',' << num(row.value) << ',' << row.unit << ','
          << csv_cell(row.baseline) << ',' << num(row.base) << ',' << num(row.ratio) << ',' << csv_cell(row.note) << '\n';
    if (!f) throw ImageFileError("cannot write " + path.string());
}

void write_perf_markdown(const std::filesystem::path& path, const PerfResult& r) {
    std::ofstream f = open(path);
    f << "# lambert bench perf\n\nDevice: " << r.device << "  \nGPU time: " << r.timing_method
      << "  \nFrame: record + submit + wait, including the readback to the host buffer; medians.\n\n"
      << "| group | case | value | unit | baseline | baseline value | ratio | note |\n|---|---|---:|---|---|---:|---:|---|\n";
    for (const PerfRow& row : r.rows)
        f << "| " << row.group << " | " << row.name << " | " << num(row.value) << " | " << row.unit << " | " << row.baseline
          << " | " << num(row.base) << " | " << num(row.ratio) << " | " << row.note << " |\n";
    if (!r.skipped.empty()) {
        f << "\nSkipped:\n\n";
        for (const std::string& s : r.skipped) f << "- " << s << "\n";
    }
    if (!f) throw ImageFileError("cannot write " + path.string());
}

}  // namespace lambert::bench
