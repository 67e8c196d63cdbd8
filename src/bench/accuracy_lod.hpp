// The level-of-detail rows of `lambert bench accuracy` (--lod-error, scene/mesh_lod.hpp): each
// model drawn in full and simplified for several pixel bounds, with the triangles kept, the
// frame time (median and range over repeated frames, taken round-robin over the bounds so that
// load from elsewhere spreads over all of them) and the pixel error measured against the full
// mesh's frame of the same size (not against an analytic reference: the full mesh is what the
// simplification approximates).
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/accuracy_plot.hpp"
#include "math/camera.hpp"
#include "scene/scene.hpp"

namespace lambert::vk { class Context; }

namespace lambert::bench {

struct LodModel {
    std::string name;  // e.g. "bunny.obj"
    Scene scene;       // loaded for the bench's size, camera fitted
};

struct LodRow {
    std::string model;
    Extent size;
    double bound_px = 0.0;        // 0: the full mesh
    uint64_t triangles = 0;       // drawn (a mesh drawn twice counts twice)
    uint64_t full_triangles = 0;  // of the full mesh, for the share kept
    double simplify_ms = 0.0;     // simplify_for_lod's wall time, once
    double frame_ms = 0.0;        // median over the timed frames (GPU timestamps, else fence wall time)
    double frame_lo_ms = 0.0, frame_hi_ms = 0.0;  // their range
    int max_error = 0;            // largest |difference| of any channel against the full mesh's frame, 8-bit steps
    double mean_error = 0.0;      // mean |difference| over every channel of every pixel
    double share_over_1 = 0.0;    // share of pixels with some channel off by more than 1 step
    bool pareto = false;          // on the front of (frame_ms, mean_error) for its model and size
};

// The bounds the rows use, after the full mesh (0).
std::vector<double> lod_bounds(bool quick);

// Renders every model at `size`, full and at each of lod_bounds(quick), `warmup` untimed and
// `frames` timed frames each (round-robin). Progress lines to `progress` (nullptr: silent).
std::vector<LodRow> run_lod_rows(const vk::Context& ctx, const std::vector<LodModel>& models, Extent size, bool quick,
                                 int warmup, int frames, std::FILE* progress);

// lod.csv, and the markdown section (a table per model) that accuracy.md appends.
void write_lod_csv(const std::filesystem::path& path, const std::vector<LodRow>& rows);
std::string lod_markdown(const std::vector<LodRow>& rows, const std::vector<std::string>& skipped);

// The Pareto plot of the rows: lod-plot.dat and lod.gp in `dir`, and lod.png by gnuplot when it
// is installed (as write_plot: a missing or failing gnuplot is no error). One panel per model:
// mean error (log, 0 drawn at 1e-4) against frame time, each point labelled with its PX, the
// front as a dashed line. Throws std::runtime_error when the data or script cannot be written.
PlotOutcome write_lod_plot(const std::filesystem::path& dir, const std::vector<LodRow>& rows);

}  // namespace lambert::bench
