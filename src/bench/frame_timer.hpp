// FrameTimer: the bench's timing, as a FrameHook (render/frame_loop.hpp) on frames rendered one
// at a time by a FrameLoop (clear, draws, and the readback to the host buffer unless its target
// has it off), timed two ways:
//   - GPU time: Vulkan timestamps written as the first command of the command buffer and after
//     the target's output (the readback copy), when the queue family has timestampValidBits > 0
//     (lavapipe: 64 bits, timestampPeriod 1 ns);
//   - wall time: steady_clock from just before vkQueueSubmit2 to the return of vkWaitForFences.
// One frame at a time: its two queries are reused by the next frame.
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "math/camera.hpp"
#include "render/frame_loop.hpp"
#include "vk/handle.hpp"

namespace lambert {
class Renderer;
namespace vk { class Context; }
}  // namespace lambert

namespace lambert::bench {

struct FrameTime {
    double wall_ms = 0.0;
    double gpu_ms = 0.0;  // 0 without timestamp support
};

struct FrameTimes {
    std::vector<double> gpu_ms;   // empty without timestamp support
    std::vector<double> wall_ms;
};

class FrameTimer final : public FrameHook {
public:
    explicit FrameTimer(const vk::Context& ctx);

    bool has_timestamps() const { return static_cast<bool>(queries_); }

    // Renders one frame through `loop` and waits for it (FrameLoop::render): afterwards the
    // loop's target holds it. `renderer` must use the format of the target's images.
    FrameTime frame(FrameLoop& loop, Renderer& renderer, const Camera& camera);

    // `warmup` untimed frames, then `frames` timed ones, all of the same renderer.
    FrameTimes run(FrameLoop& loop, Renderer& renderer, const Camera& camera, int warmup, int frames);

    // FrameHook: the timestamps and the wall clock of the frame being rendered.
    void begin_commands(VkCommandBuffer cmd) override;
    void end_commands(VkCommandBuffer cmd) override;
    void submitting(uint64_t frame) override;
    void completed(uint64_t frame) override;

private:
    const vk::Context& ctx_;
    vk::Unique<VkQueryPool, vkDestroyQueryPool> queries_;  // 2 timestamps; empty when unsupported
    uint64_t timestamp_mask_ = 0;
    double ns_per_tick_ = 1.0;
    std::chrono::steady_clock::time_point submitted_at_;  // just before vkQueueSubmit2
    FrameTime last_;
};

// The median of `values` (the mean of the middle two for an even count); NaN when empty.
double median(std::vector<double> values);

}  // namespace lambert::bench
