#include "bench/perf_batch.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bench/frame_timer.hpp"
#include "bench/perf_process.hpp"

namespace lambert::bench {
namespace {

// Four shapes of pipeline (lecture colour, per-vertex, materials with a highlight, a point
// light), two scenes each with different meshes and colours.
std::vector<std::filesystem::path> write_inputs(const std::filesystem::path& dir) {
    const char* bodies[8] = {
        R"("nodes": [ { "mesh": "sphere", "color": [0.8, 0.3, 0.2] } ])",
        R"("nodes": [ { "mesh": "torus", "color": [0.2, 0.6, 0.8] } ])",
        R"("nodes": [ { "mesh": "cube", "color": [0.5, 0.7, 0.2], "transform": [ { "scale": [1, 0.5, 2] } ] } ])",
        R"("nodes": [ { "mesh": "cylinder", "color": [0.7, 0.7, 0.2], "transform": [ { "scale": [0.5, 1, 1.5] } ] } ])",
        R"("nodes": [ { "mesh": "sphere", "material": { "diffuse": [0.6, 0.2, 0.2], "specular": [1, 1, 1], "shininess": 40 } } ])",
        R"("nodes": [ { "mesh": "torus", "material": { "diffuse": [0.2, 0.2, 0.6], "specular": [1, 1, 1], "shininess": 20 } } ])",
        R"("lights": [ { "type": "point", "position": [2, 3, 4] } ], "nodes": [ { "mesh": "cube", "color": [0.9, 0.9, 0.9] } ])",
        R"("lights": [ { "type": "point", "position": [-2, 3, 4] } ], "nodes": [ { "mesh": "plane", "color": [0.4, 0.8, 0.4] } ])",
    };
    std::vector<std::filesystem::path> files;
    for (int i = 0; i < 8; ++i) {
        const std::filesystem::path p = dir / ("input-" + std::to_string(i) + ".json");
        std::ofstream(p) << "{ \"lambert\": 1, " << bodies[i] << " }\n";
        files.push_back(p);
    }
    return files;
}

}  // namespace

void run_batch_rows(const PerfOptions& o, PerfResult& result, std::FILE* log) {
    const std::filesystem::path dir = o.out / "batch";
    std::filesystem::create_directories(dir / "batch");
    std::filesystem::create_directories(dir / "single");
    const std::vector<std::filesystem::path> inputs = write_inputs(dir);
    const std::string size = std::to_string(o.size.width) + "x" + std::to_string(o.size.height);
    std::vector<std::string> batch = {o.lambert.string(), "render"};
    for (const auto& p : inputs) batch.push_back(p.string());
    batch.insert(batch.end(), {"--size", size, "-o", (dir / "batch" / "{model}.png").string()});
    const double n = double(inputs.size());

    std::vector<double> batch_ms, single_ms, saving;
    const int rounds = o.quick ? 1 : std::max(3, o.runs);
    std::string failure;
    for (int round = 0; round < rounds; ++round) {
        double b = 0.0, s = 0.0;
        for (int part = 0; part < 2; ++part) {
            if ((part == 0) == (round % 2 == 0)) {
                const ProcessResult r = run_process(batch);
                if (r.exit_code != 0) failure = r.output;
                b = r.wall_ms;
            } else {
                for (const auto& p : inputs) {
                    const ProcessResult r = run_process({o.lambert.string(), "render", p.string(), "--size", size, "-o",
                                                         (dir / "single" / (p.stem().string() + ".png")).string()});
                    if (r.exit_code != 0) failure = r.output;
                    s += r.wall_ms;
                }
            }
        }
        batch_ms.push_back(b / n);
        single_ms.push_back(s / n);
        saving.push_back((s - b) / n);
    }
    if (!failure.empty()) {
        result.skipped.push_back("batch: lambert render failed: " + failure);
        return;
    }
    const auto [blo, bhi] = std::minmax_element(batch_ms.begin(), batch_ms.end());
    const auto [slo, shi] = std::minmax_element(single_ms.begin(), single_ms.end());
    const auto [vlo, vhi] = std::minmax_element(saving.begin(), saving.end());
    char note[256];
    std::snprintf(note, sizeof note, "%d rounds; batch %.1f-%.1f, separate %.1f-%.1f ms a file; saving %.1f-%.1f ms a file",
                  rounds, *blo, *bhi, *slo, *shi, *vlo, *vhi);
    const std::string name = "8 scene files (4 pipeline shapes) at " + size + ": per file";
    result.rows.push_back({"batch", name, median(batch_ms), "8 separate processes", median(single_ms),
                           ratio_of(median(batch_ms), median(single_ms)), "ms", note});
    result.rows.push_back({"batch", name + ", saved", median(saving), "", NAN, NAN, "ms", note});
    std::fprintf(log, "batch: %.1f ms a file in one process vs %.1f ms in separate ones: %.1f ms saved a file (%s)\n",
                 median(batch_ms), median(single_ms), median(saving), note);
}

}  // namespace lambert::bench
