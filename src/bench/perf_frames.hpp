// In-process rows of `bench perf`: frame time against the clear-and-readback floor, the
// bunny-class frame, frustum culling, a model file's frame, capture throughput, and model load
// time and memory. Each function appends rows to `result`.
#pragma once

#include <cstdio>

#include "bench/perf_types.hpp"

namespace lambert::vk { class Context; }

namespace lambert::bench {

// Load time of options.model (median of runs) and the process's VmHWM before and after the
// first load. Call before any Vulkan object exists, so the peak is the loader's.
void run_load_rows(const PerfOptions& options, PerfResult& result, std::FILE* log);

// Frame = record + submit + wait including the readback, timed on the CPU (median of
// options.frames after options.warmup), paired frame by frame with the floor; plus the GPU
// time of the same frames from timestamp queries where the queue supports them.
void run_frame_rows(const vk::Context& ctx, const PerfOptions& options, PerfResult& result, std::FILE* log);

// The cost of each term of the classic model: the sphere scene lit by the lecture's model (scene
// ambient + one directional diffuse light) against the same scene with one term added (specular,
// a point light instead, a spot light instead, emission, 8 lights), paired frame by frame,
// options.term_rounds times; the median ratio and its range over the rounds.
void run_term_rows(const vk::Context& ctx, const PerfOptions& options, PerfResult& result, std::FILE* log);

// The cost of --msaa 4 and 8 (where the device has them): the default scene and a 100k-triangle
// sphere, each frame (render, resolve, readback) paired with the same scene at one sample,
// options.term_rounds rounds; the median ratio and its range.
void run_msaa_rows(const vk::Context& ctx, const PerfOptions& options, PerfResult& result, std::FILE* log);

// `render --frames N` throughput against render-only and encode-only throughput.
void run_capture_rows(const vk::Context& ctx, const PerfOptions& options, PerfResult& result, std::FILE* log);

}  // namespace lambert::bench
