// Multi-frame capture (`lambert render --frames N`, and the capture rows of `lambert bench perf`):
// a turntable of the scene's camera written as numbered PNGs through a PngSink of kCaptureSlots
// slots, so that the PNG encoding of frame k overlaps the rendering of frames k+1 and k+2
// (FrameLoop::run has the schedule).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "image/output_format.hpp"
#include "math/camera.hpp"
#include "render/output_name.hpp"

namespace lambert {

class Renderer;
namespace vk { class Context; }

struct CaptureOptions {
    uint32_t frames = 1;
    double turn_degrees = 360.0;  // total camera turn over all frames (frame k at k/N of it)
    std::string model;            // the {model} field of the output names (render/output_name.hpp)
    // MSAA samples per pixel (a VkSampleCountFlagBits value: 1, 2, 4, 8); the renderer passed to
    // capture_frames must have been made with this sample count.
    uint32_t samples = 1;
    // The absolute frame numbers to render, ascending, each below `frames` (a frame range, a
    // shard); nullopt: all of 0 .. frames - 1. Frame k is turned by k/frames of the turn and
    // named output.path(k, frames, model) whichever others are rendered with it.
    std::optional<std::vector<uint32_t>> frame_list;
    // The files' format (image/output_format.hpp); the renderer must have been made with the
    // colour format it needs (float for every format but 8-bit PNG).
    OutputSpec output;
    // Optional: called with (i, M) once the i-th of the M frames rendered is queued for writing,
    // and with (M, M) when every frame is written.
    std::function<void(uint32_t done, uint32_t total)> progress;
    // Optional: polled between frames; true stops the capture (CaptureStats::cancelled). The
    // frames queued by then are still written whole; no other file is started.
    std::function<bool()> cancelled;
    // Optional: called with a frame's absolute number once it is queued for writing (it is then
    // written whole even if the capture stops), with the wall time since the previous one was
    // queued (or since the capture started).
    std::function<void(uint32_t frame, double seconds)> frame_done;
};

struct CaptureStats {
    uint32_t written = 0;  // frames queued for writing (all of the list unless cancelled)
    double seconds = 0.0;
    bool cancelled = false;
    // Frames that covered no sample, and the absolute number of the first, when the renderer counts coverage
    // (Renderer::set_coverage_query); 0 otherwise.
    uint32_t empty = 0;
    uint32_t first_empty = 0;
};

// Frames in flight in a capture: the renderer passed to capture_frames must have at least this
// many frame slots.
inline constexpr uint32_t kCaptureSlots = 3;

// Renders and writes every frame, frame k to output.path(k, frames, model). Memory is bounded: kCaptureSlots frames' images (the ones
// rendering, the one being encoded). Output is deterministic. Throws like write_png on an output
// error (frames already written stay, none is partial).
CaptureStats capture_frames(const vk::Context& ctx, Renderer& renderer, const Camera& camera, Extent extent,
                            const OutputName& output, const CaptureOptions& options);

}  // namespace lambert
