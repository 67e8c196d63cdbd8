// The goal rows of `bench perf` (bench/perf_goals.hpp) from made-up measured rows: each ratio is
// computed from the rows it names and judged against its limit in the right direction; a goal
// whose rows are missing is reported as not measured, with the reason.
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "bench/perf_goals.hpp"

namespace lambert::bench {
namespace {

PerfOptions options() {
    PerfOptions o;
    o.size = {1920, 1080};
    return o;
}

const PerfRow& goal_row(const PerfResult& r, const std::string& start) {
    for (const PerfRow& row : r.rows)
        if (row.group == "goal" && row.name.rfind(start, 0) == 0) return row;
    throw std::runtime_error("no goal row " + start);
}

PerfResult measured(double capture_fps, double bound_ratio, double render_fps, double one_shot_ratio, double first_ms,
                    double floor_ms) {
    PerfResult r;
    const std::string label = "default scene, 24 frames at 1920x1080";
    r.rows.push_back({"frame", "0 tris at 1920x1080", 3.0, "floor (clear + readback)", floor_ms, NAN, "ms", ""});
    r.rows.push_back({"capture", label + ": render --frames N", capture_fps, "render-only (slower)", render_fps, NAN, "frames/s", ""});
    r.rows.push_back({"capture", label + ": render --frames N vs CPU bound", capture_fps, "cores", capture_fps / bound_ratio,
                      bound_ratio, "frames/s", ""});
    r.rows.push_back({"capture", label + ": render-only", render_fps, "", NAN, NAN, "frames/s", ""});
    r.rows.push_back({"one-shot", "one-shot Box.glb at 1920x1080", 100.0, "f3d", 100.0 / one_shot_ratio, one_shot_ratio, "ms", ""});
    r.rows.push_back({"startup", "one-shot Box.glb at 1920x1080: first frame (incl. readback)", first_ms, "", NAN, NAN, "ms", ""});
    return r;
}

// The peer row of run_peer_rows: lambert's bunny frame against glmark2's.
void add_bunny(PerfResult& r, double ours_ms, double glmark2_ms) {
    r.rows.push_back({"peer",
                      "glmark2's bunny.obj 70k tris (69666) at 1920x1080, no readback vs glmark2 phong bunny (the same "
                      "69,666 tris)",
                      ours_ms, "glmark2", glmark2_ms, ours_ms / glmark2_ms, "ms", ""});
}

TEST(PerfGoals, MetAndNotMetInTheRightDirection) {
    PerfResult r = measured(/*capture*/ 50.0, /*bound*/ 0.96, /*render-only*/ 60.0, /*one-shot*/ 0.10, /*first*/ 10.0,
                            /*floor*/ 4.0);
    std::FILE* log = std::tmpfile();
    add_goal_rows(options(), r, log);
    const PerfRow& bound = goal_row(r, "capture: render --frames N / CPU bound");
    EXPECT_DOUBLE_EQ(bound.value, 0.96);
    EXPECT_NE(bound.note.find(": met"), std::string::npos) << bound.note;
    const PerfRow& render = goal_row(r, "capture: render --frames N / render-only");
    EXPECT_NEAR(render.value, 50.0 / 60.0, 1e-12);
    EXPECT_NE(render.note.find(": not met"), std::string::npos) << render.note;  // 0.83 < 0.9
    const PerfRow& f3d = goal_row(r, "one-shot Box.glb at 1920x1080 / f3d");
    EXPECT_NE(f3d.note.find(": met"), std::string::npos) << f3d.note;  // 0.10 <= 0.12
    const PerfRow& first = goal_row(r, "one-shot Box.glb at 1920x1080: first frame");
    EXPECT_DOUBLE_EQ(first.value, 2.5);
    EXPECT_NE(first.note.find(": met"), std::string::npos) << first.note;  // 2.5 <= 3
    std::fclose(log);
}

TEST(PerfGoals, AboveTheLimitIsNotMetForUpperBounds) {
    PerfResult r = measured(50.0, 0.80, 52.0, 0.30, 40.0, 4.0);
    std::FILE* log = std::tmpfile();
    add_goal_rows(options(), r, log);
    EXPECT_NE(goal_row(r, "capture: render --frames N / CPU bound").note.find(": not met"), std::string::npos);
    EXPECT_NE(goal_row(r, "capture: render --frames N / render-only").note.find(": met"), std::string::npos);  // 0.96
    EXPECT_NE(goal_row(r, "one-shot Box.glb at 1920x1080 / f3d").note.find(": not met"), std::string::npos);
    EXPECT_NE(goal_row(r, "one-shot Box.glb at 1920x1080: first frame").note.find(": not met"), std::string::npos);  // 10x
    std::fclose(log);
}

TEST(PerfGoals, TheBunnyAgainstGlmark2IsMetAtMostSevenTenths) {
    for (const auto& [ours, met] : {std::pair{13.9, true}, std::pair{14.0, true}, std::pair{14.1, false}}) {
        PerfResult r;
        add_bunny(r, ours, 20.0);
        std::FILE* log = std::tmpfile();
        PerfOptions o = options();
        o.bunny_only = true;  // the goal alone, as bench perf --bunny-only adds it
        add_goal_rows(o, r, log);
        ASSERT_EQ(r.rows.size(), 2u);
        const PerfRow& g = goal_row(r, "glmark2's bunny.obj frame / glmark2 phong bunny");
        EXPECT_DOUBLE_EQ(g.value, ours / 20.0);
        EXPECT_EQ(g.note.find(": not met") == std::string::npos && g.note.find(": met") != std::string::npos, met) << g.note;
        std::fclose(log);
    }
}

TEST(PerfGoals, MissingRowsAreNotMeasured) {
    PerfResult r;
    std::FILE* log = std::tmpfile();
    add_goal_rows(options(), r, log);
    int goals = 0;
    for (const PerfRow& row : r.rows) {
        ASSERT_EQ(row.group, "goal");
        EXPECT_NE(row.note.find(": not measured: "), std::string::npos) << row.note;
        EXPECT_FALSE(std::isfinite(row.value));
        ++goals;
    }
    EXPECT_EQ(goals, 5);  // the bunny, the two capture goals, the one-shot and its first frame
    std::fclose(log);
}

}  // namespace
}  // namespace lambert::bench
