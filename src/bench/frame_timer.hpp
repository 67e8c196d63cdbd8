// FrameTimer: renders frames of a Renderer into FrameImages, one submission each (clear, draws,
// readback to the host buffer, unless asked not to), waits for each, and times them two ways:
//   - GPU time: Vulkan timestamps written at the start of the command buffer and after the
//     readback copy, when the queue family has timestampValidBits > 0 (lavapipe: 64 bits,
//     timestampPeriod 1 ns);
//   - wall time: steady_clock from just before vkQueueSubmit2 to the return of vkWaitForFences.
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "math/camera.hpp"
#include "render/frame_images.hpp"
#include "render/renderer.hpp"
#include "vk/handle.hpp"

namespace lambert::vk { class Context; }

namespace lambert::bench {

struct FrameTime {
    double wall_ms = 0.0;
    double gpu_ms = 0.0;  // 0 without timestamp support
};

struct FrameTimes {
    std::vector<double> gpu_ms;   // empty without timestamp support
    std::vector<double> wall_ms;
};

class FrameTimer {
public:
    explicit FrameTimer(const vk::Context& ctx);

    bool has_timestamps() const { return static_cast<bool>(queries_); }

    // Renders one frame and waits for it: afterwards images.pixels() holds it. `renderer` must
    // use images.format(). Without `readback` the frame ends with rendering (as a peer that
    // draws into an off-screen framebuffer does); images.pixels() is then stale.
    FrameTime frame(FrameImages& images, Renderer& renderer, const Camera& camera, bool readback = true);

    // `warmup` untimed frames, then `frames` timed ones, all of the same renderer.
    FrameTimes run(FrameImages& images, Renderer& renderer, const Camera& camera, int warmup, int frames,
                   bool readback = true);

private:
    const vk::Context& ctx_;
    vk::UniqueCommandPool pool_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    vk::UniqueFence fence_;
    vk::Unique<VkQueryPool, vkDestroyQueryPool> queries_;  // 2 timestamps; empty when unsupported
    uint64_t timestamp_mask_ = 0;
    double ns_per_tick_ = 1.0;
};

// The median of `values` (the mean of the middle two for an even count); NaN when empty.
double median(std::vector<double> values);

}  // namespace lambert::bench
