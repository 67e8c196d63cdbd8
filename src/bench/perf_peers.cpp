#include "bench/perf_peers.hpp"

#include <algorithm>

#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "bench/frame_timer.hpp"
#include "bench/perf_process.hpp"

namespace lambert::bench {
namespace {

std::string size_arg(Extent e) { return std::to_string(e.width) + "x" + std::to_string(e.height); }

struct Runs {
    std::vector<double> wall_ms, rss_mb;
    int failures = 0;
    std::string last_output;
};

Runs repeat(const std::vector<std::string>& argv, const std::vector<std::string>& env, int runs) {
    Runs r;
    for (int i = 0; i < runs; ++i) {
        const ProcessResult p = run_process(argv, env);
        if (p.exit_code != 0) {
            ++r.failures;
            r.last_output = p.output;
            continue;
        }
        r.wall_ms.push_back(p.wall_ms);
        r.rss_mb.push_back(p.max_rss_mb);
    }
    return r;
}

// glmark2 prints e.g. "[shading] shading=phong: FPS: 79 FrameTime: 12.658 ms".
double glmark2_frame_ms(const std::string& output) {
    const std::regex re(R"(FrameTime:\s*([0-9.]+)\s*ms)");
    std::smatch m;
    return std::regex_search(output, m, re) ? std::stod(m[1].str()) : NAN;
}

void one_shot_rows(const PerfOptions& o, const std::filesystem::path& model, const std::string& display,
                   PerfResult& result, std::FILE* log) {
    const std::filesystem::path png = o.out / "one-shot-lambert.png";
    std::vector<std::string> ours = {o.lambert.string(), "render", model.string(), "--size", size_arg(o.size), "-o",
                                     png.string()};
    if (o.validation) ours.push_back("--validation");
    if (!o.device.empty()) ours.insert(ours.end(), {"--device", o.device});
    const int runs = o.quick ? 1 : o.runs;
    const std::string name = "one-shot " + model.filename().string() + " at " + size_arg(o.size);
    const bool f3d = !o.quick && !display.empty() && have_program("f3d");
    // Alternate the two programs run by run so that both see the same machine load.
    Runs a, b;
    for (int i = 0; i < runs; ++i) {
        const Runs x = repeat(ours, {}, 1);
        a.wall_ms.insert(a.wall_ms.end(), x.wall_ms.begin(), x.wall_ms.end());
        a.rss_mb.insert(a.rss_mb.end(), x.rss_mb.begin(), x.rss_mb.end());
        a.failures += x.failures;
        if (x.failures) a.last_output = x.last_output;
        if (!f3d) continue;
        const Runs y = repeat({"f3d", "--output=" + (o.out / "one-shot-f3d.png").string(),
                               "--resolution=" + std::to_string(o.size.width) + "," + std::to_string(o.size.height),
                               model.string()},
                              {"DISPLAY=" + display}, 1);
        b.wall_ms.insert(b.wall_ms.end(), y.wall_ms.begin(), y.wall_ms.end());
        b.rss_mb.insert(b.rss_mb.end(), y.rss_mb.begin(), y.rss_mb.end());
        b.failures += y.failures;
        if (y.failures) b.last_output = y.last_output;
    }
    if (a.failures) result.skipped.push_back(name + ": lambert render failed: " + a.last_output);
    if (a.wall_ms.empty()) return;
    const double ours_ms = median(a.wall_ms);
    const double f3d_ms = b.wall_ms.empty() ? NAN : median(b.wall_ms);
    result.rows.push_back({"one-shot", name, ours_ms, "f3d --output (Xvfb)", f3d_ms, ratio_of(ours_ms, f3d_ms), "ms",
                           "whole processes, median of " + std::to_string(a.wall_ms.size()) + "; goal <= 0.25"});
    result.rows.push_back({"memory", name + ": peak RSS", median(a.rss_mb), "f3d peak RSS",
                           b.rss_mb.empty() ? NAN : median(b.rss_mb),
                           ratio_of(median(a.rss_mb), b.rss_mb.empty() ? NAN : median(b.rss_mb)), "MB",
                           "VmHWM of the child, polled every 5 ms"});
    if (!f3d)
        result.skipped.push_back(name + ": f3d comparison skipped (" +
                                 std::string(o.quick ? "--quick" : display.empty() ? "no Xvfb" : "f3d not installed") + ")");
    else if (b.failures)
        result.skipped.push_back(name + ": f3d failed: " + b.last_output);
    std::fprintf(log, "%s: %.0f ms, f3d %.0f ms\n", name.c_str(), ours_ms, f3d_ms);

    // Where the one-shot's time goes: one more run with --timings (app/stage_timer.hpp).
    ours.push_back("--timings");
    const ProcessResult t = run_process(ours);
    const std::regex stage(R"(timings: (.*\S)\s+([0-9.]+) ms)");
    for (auto it = std::sregex_iterator(t.output.begin(), t.output.end(), stage); it != std::sregex_iterator(); ++it)
        result.rows.push_back({"startup", name + ": " + (*it)[1].str(), std::stod((*it)[2].str()), "", NAN, NAN, "ms",
                               "lambert render --timings, one run"});
}

}  // namespace

void run_peer_rows(const PerfOptions& o, PerfResult& result, std::FILE* log) {
    const bool want_x = !o.quick && (have_program("f3d") || have_program("glmark2"));
    XvfbServer x(size_arg(o.size) + "x24");
    const std::string display = want_x ? x.display() : "";

    // glmark2's phong-shaded bunny against lambert's frame of the same bunny.obj. The shading
    // scene's default model is the cat (14,348 triangles): model=bunny (69,666) must be named.
    const PerfRow* bunny = nullptr;
    for (const PerfRow& r : result.rows)
        if (r.group == "bunny") bunny = &r;
    if (o.quick || !have_program("glmark2") || display.empty() || !bunny) {
        result.skipped.push_back(std::string("glmark2 comparison skipped (") +
                                 (o.quick ? "--quick" : !have_program("glmark2") ? "glmark2 not installed (Debian glmark2-x11)"
                                                        : display.empty()        ? "no Xvfb"
                                                                                 : "no bunny row") + ")");
    } else {
        // Three runs of 3 s, median: a separate process cannot alternate frames with ours.
        std::vector<double> frames;
        std::string failure;
        for (int run = 0; run < 3; ++run) {
            const ProcessResult g = run_process({"glmark2", "--off-screen", "-b", "shading:shading=phong:model=bunny:duration=3",
                                                 "-s", std::to_string(o.size.width) + "x" + std::to_string(o.size.height)},
                                                {"DISPLAY=" + display});
            const double ms = glmark2_frame_ms(g.output);
            if (std::isnan(ms)) failure = "exit " + std::to_string(g.exit_code) + ": " + g.output.substr(0, 400);
            else frames.push_back(ms);
        }
        if (frames.empty()) {
            result.skipped.push_back("glmark2: no FrameTime in its output (" + failure + ")");
        } else {
            const double ms = median(frames);
            const auto [lo, hi] = std::minmax_element(frames.begin(), frames.end());
            const double ours = bunny->value;
            result.rows.push_back({"peer", bunny->name + " vs glmark2 phong bunny (the same 69,666 tris)", ours,
                                   "glmark2 shading=phong model=bunny FrameTime", ms, ratio_of(ours, ms), "ms",
                                   "neither frame reads back; glmark2 median of " + std::to_string(frames.size()) +
                                       " runs (" + std::to_string(*lo) + " to " + std::to_string(*hi) + " ms); goal <= 0.7"});
            std::fprintf(log, "glmark2 phong bunny: %.2f ms a frame (%.2f to %.2f); lambert %.2f ms\n", ms, *lo, *hi, ours);
        }
    }

    if (o.bunny_only) return;
    // One-shot renders: the small Box.glb and the model file (whose absence run_load_rows reports).
    if (o.box.empty())
        result.skipped.push_back("one-shot Box.glb: no model (" + o.missing_data + ")");
    else if (!std::filesystem::exists(o.box))
        result.skipped.push_back("one-shot Box.glb: " + o.box.string() + " not found");
    else
        one_shot_rows(o, o.box, display, result, log);
    if (!o.model.empty() && std::filesystem::exists(o.model) && o.model != o.box)
        one_shot_rows(o, o.model, display, result, log);
}

}  // namespace lambert::bench
