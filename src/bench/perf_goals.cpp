#include "bench/perf_goals.hpp"

#include <cmath>
#include <string>

namespace lambert::bench {
namespace {

std::string size_text(Extent e) { return std::to_string(e.width) + "x" + std::to_string(e.height); }

bool ends_with(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

const PerfRow* find_row(const PerfResult& r, const std::string& group, const std::string& name_tail) {
    for (const PerfRow& row : r.rows)
        if (row.group == group && ends_with(row.name, name_tail)) return &row;
    return nullptr;
}

// One goal row: `value` against `limit`; met when value <= limit (at_most) or >= limit.
void goal(PerfResult& result, std::FILE* log, const std::string& name, double value, const std::string& baseline,
          double limit, bool at_most, const std::string& missing) {
    const bool measured = std::isfinite(value);
    const bool met = measured && (at_most ? value <= limit : value >= limit);
    const std::string verdict = !measured ? "not measured: " + missing : met ? "met" : "not met";
    result.rows.push_back({"goal", name, value, "goal: " + baseline, limit, NAN, "ratio",
                           std::string(at_most ? "goal <= " : "goal >= ") + std::to_string(limit).substr(0, 4) + ": " +
                               verdict});
    if (measured)
        std::fprintf(log, "goal %s: %.3f (%s %.2f): %s\n", name.c_str(), value, at_most ? "<=" : ">=", limit, verdict.c_str());
    else
        std::fprintf(log, "goal %s: %s\n", name.c_str(), verdict.c_str());
}

}  // namespace

void add_goal_rows(const PerfOptions& o, PerfResult& result, std::FILE* log) {
    // glmark2's phong bunny against lambert's frame of the same bunny.obj (run_peer_rows).
    const bool capture_only = o.capture_only, bunny_only = o.bunny_only;
    if (!capture_only) {
        const PerfRow* peer = find_row(result, "peer", "vs glmark2 phong bunny (the same 69,666 tris)");
        goal(result, log, "glmark2's bunny.obj frame / glmark2 phong bunny", peer ? peer->ratio : NAN,
             "glmark2 shading=phong model=bunny FrameTime", 0.7, true, "no glmark2 row (see skipped)");
    }
    if (bunny_only) return;
    // Capture (render --frames N): the capture rows of run_capture_rows.
    const PerfRow* bound = find_row(result, "capture", ": render --frames N vs CPU bound");
    const PerfRow* capture = find_row(result, "capture", ": render --frames N");
    const PerfRow* render_only = find_row(result, "capture", ": render-only");
    goal(result, log, "capture: render --frames N / CPU bound", bound ? bound->ratio : NAN,
         "cores available / (render + encode CPU ms a frame)", 0.95, false, "no capture rows");
    goal(result, log, "capture: render --frames N / render-only", capture && render_only ? capture->value / render_only->value : NAN,
         "render-only frames/s", 0.9, false, "no capture rows");
    if (capture_only) return;

    // One-shot Box.glb against f3d, and its first frame against the clear + readback floor.
    const std::string at = " at " + size_text(o.size);
    const PerfRow* one_shot = find_row(result, "one-shot", "Box.glb" + at);
    goal(result, log, "one-shot Box.glb" + at + " / f3d --output", one_shot ? one_shot->ratio : NAN, "f3d --output (Xvfb)",
         0.12, true, one_shot ? "f3d not run (see skipped)" : "no one-shot row of Box.glb");
    const PerfRow* first = find_row(result, "startup", "Box.glb" + at + ": first frame (incl. readback)");
    const PerfRow* floor = find_row(result, "frame", "0 tris" + at);
    goal(result, log, "one-shot Box.glb" + at + ": first frame / clear + readback floor",
         first && floor && floor->base > 0.0 ? first->value / floor->base : NAN, "floor (clear + readback), in process",
         3.0, true, "no start-up or floor row");
}

}  // namespace lambert::bench
