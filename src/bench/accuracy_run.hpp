// `lambert bench accuracy` without the command line: renders every bench scene at every size in
// every configuration, times the frames and compares each frame with the reference.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/accuracy_compare.hpp"
#include "bench/accuracy_configs.hpp"
#include "math/camera.hpp"

namespace lambert::vk { class Context; }

namespace lambert::bench {

struct BenchOptions {
    std::vector<Extent> sizes;  // each renders every scene and configuration
    int frames = 10;            // timed frames per configuration (>= 1)
    int warmup = 2;             // untimed frames before them (pipeline compilation, caches)
    bool quick = false;         // config_grid(true)
    // The textured floor's scenes render at this size alone (not `sizes`): their reference is a
    // footprint integral per pixel, and one size shows the filters.
    Extent floor_size{256, 256};
    // When not empty: write each reference (reference-SCENE-WxH.png) and each rendered frame
    // (SCENE-WxH-CONFIG.png) there, for inspection.
    std::filesystem::path image_dir;
};

struct Row {
    std::string scene;
    Extent size;
    Config config;
    uint64_t triangles = 0;
    double frame_ms = 0.0;  // median over the timed frames: GPU timestamps, or wall time without them
    double frame_ms_min = 0.0, frame_ms_max = 0.0;  // the fastest and slowest of those frames
    double wall_ms = 0.0;   // median fence wall time (submit to the end of the wait)
    PixelErrors errors;
    LinearErrors linear;          // the same frame from a float colour target, in linear units
    double float_vs_8bit = 0.0;   // largest |8-bit - 255 * float| off the edges, in 8-bit steps
    bool pareto_interior = false;  // on the front of (frame_ms, linear.interior_rms) for its scene and size
    bool pareto_edge = false;      // on the front of (frame_ms, edge_rms)
};

struct BenchResult {
    std::vector<Row> rows;      // scene-major, then size, then config_grid order
    std::string time_source;    // "Vulkan timestamps" or "fence wall time"
    std::string device;         // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string driver;         // e.g. "Mesa 22.3.6 (LLVM 15.0.6)"; empty when unknown
    int frames = 0;
    int warmup = 0;
    bool has_linear = true;     // rows carry LinearErrors (false for a CSV written before they existed)
    // /proc/loadavg's 1, 5 and 15 minute load averages before and after the run (empty where
    // there is no /proc): how much else was running on the CPUs that lavapipe renders with.
    std::string load_before, load_after;
    // Whether the device offers samplerAnisotropy, and its maxSamplerAnisotropy: without it the
    // floor has no anisotropic rows. Empty for a CSV.
    std::string anisotropy;
};

// Prints one line per configuration to `progress` (nullptr: silent). Throws what the renderer
// throws (std::invalid_argument for a size or sample count the device cannot do).
BenchResult run_accuracy_bench(const vk::Context& ctx, const BenchOptions& options, std::FILE* progress);

// Marks the Pareto fronts: a row is on a front when no row of the same scene and size is at
// least as fast and at least as accurate, and strictly better in one of the two. Interior
// accuracy is the linear (float target) RMS, which has no rounding floor; edge accuracy the
// 8-bit edge RMS; a row without edge pixels is on no edge front.
void mark_pareto(std::vector<Row>& rows);

}  // namespace lambert::bench
