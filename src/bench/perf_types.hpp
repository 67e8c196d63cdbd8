// `lambert bench perf`: options and the result rows every part of the benchmark fills in.
// Each row is a paired comparison measured in the same run: ours against a baseline (a floor,
// a peer program, or another path of lambert), with medians and their ratio.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "math/camera.hpp"

namespace lambert::bench {

struct PerfOptions {
    bool quick = false;               // tiny sizes, few frames, no peers, small model
    Extent size{1920, 1080};
    int frames = 15;                  // timed frames per case (median reported)
    int warmup = 3;
    int runs = 5;                     // whole-process runs for one-shot comparisons
    uint32_t capture_frames = 24;     // frames for the capture throughput rows
    std::filesystem::path out;        // output folder (also scratch for PNGs)
    std::filesystem::path model;      // glTF/glb for the one-shot, load and memory rows; empty: none
    std::filesystem::path box;        // the small glTF of the first one-shot row; empty: none
    std::string missing_data;         // why `model` or `box` is empty: where the assets were looked for
    std::filesystem::path lambert;    // this executable, for whole-process runs
    bool validation = false;
    std::string device;
    bool culling = true;              // frustum culling on in the renderer (for before/after rows)
    bool terms_only = false;          // only the "term" rows (the cost of each lighting term)
    bool msaa_only = false;           // only the "msaa" rows (the cost of 4x and 8x MSAA)
    bool encode_only = false;         // only the "encode" rows (the cost of each output format)
    bool batch_only = false;          // only the "batch" rows (what a batch of inputs saves)
    bool sizes_only = false;          // only the "size" rows (frame, readback, encode by image size)
    bool capture_only = false;        // only the "capture" rows and their goals
    bool bunny_only = false;          // only the bunny rows, the glmark2 peer row and the bunny goal
    int term_rounds = 5;              // paired rounds per lighting term (median and range reported)
    bool prep_only = false;           // only the "prep" rows (cost growth of preparing a mesh)
    uint64_t prep_max_triangles = 1u << 20;  // the largest mesh of the prep rows (--prep-big: 8M)
};

struct PerfRow {
    std::string group;     // "frame", "peer", "startup", "capture", "load", ...
    std::string name;      // the case, e.g. "sphere 100k tris"
    double value = 0.0;    // ours (median)
    std::string baseline;  // what it is compared with
    double base = 0.0;     // the baseline's median (NaN: none)
    double ratio = 0.0;    // value / base (NaN: none)
    std::string unit;      // "ms", "MB", "frames/s"
    std::string note;      // method, sample counts, a skip reason
};

struct PerfResult {
    std::string device;
    std::string timing_method;  // how GPU time was taken
    std::vector<PerfRow> rows;
    std::vector<std::string> skipped;  // one line per skipped comparison, with the reason
};

// Ratio helper: NaN when the baseline is missing or zero.
double ratio_of(double value, double base);

}  // namespace lambert::bench
