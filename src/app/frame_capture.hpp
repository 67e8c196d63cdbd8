// Multi-frame capture for `lambert render --frames N`: a turntable of the scene's camera written
// as numbered PNGs, with the PNG encoding of frame k overlapping the rendering of frame k+1.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "math/camera.hpp"

namespace lambert {

class Renderer;
namespace vk { class Context; }

// "out.png", frame 7 of 120 -> "out-0007.png" (at least 4 digits, more when N needs them).
std::filesystem::path numbered_path(const std::filesystem::path& pattern, uint32_t frame, uint32_t frames);

struct CaptureOptions {
    uint32_t frames = 1;
    double turn_degrees = 360.0;   // total camera turn over all frames (frame k at k/N of it)
    bool progress = false;         // a progress bar on stderr
};

struct CaptureStats {
    uint32_t written = 0;
    double seconds = 0.0;
};

// Frames in flight in a capture: the renderer passed to capture_frames must have at least this
// many frame slots.
inline constexpr uint32_t kCaptureSlots = 3;

// Renders and writes every frame. Memory is bounded: kCaptureSlots frames' images (the one
// rendering, the ones being or waiting to be encoded). Output is deterministic.
// Throws like write_png on an output error (frames already written stay, none is partial).
CaptureStats capture_frames(const vk::Context& ctx, Renderer& renderer, const Camera& camera, Extent extent,
                            const std::filesystem::path& pattern, const CaptureOptions& options);

}  // namespace lambert
