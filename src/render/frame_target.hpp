// FrameTarget: where the frames of a FrameLoop (render/frame_loop.hpp) go. The loop is the same
// for every target, in the spirit of Granite's WSIPlatform, where headless is the same
// application on another platform:
//   - OffscreenTarget (render/offscreen_target.hpp): a ring of FrameImages read back to host
//     memory (tests, benches);
//   - PngSink (render/png_sink.hpp): the same, each frame written as a PNG file (`render`, one
//     frame or a pipelined sequence);
//   - SwapchainPresenter (viewer/swapchain_presenter.hpp): blitted to a window's swapchain and
//     presented (`view`).
//
// Contract. A target has slots() slots, each with the images of one frame; the loop records
// frame f into slot f % slots() and calls, on its own thread and in this order:
//   acquire(slot, frame, sync)  the slot's previous frame has been waited for and delivered.
//                               Returns the images to render into (the renderer must use their
//                               format()) and sets the semaphores the submission waits for and
//                               signals; or nullptr to skip the frame: nothing is recorded or
//                               submitted, and the frame number is not used up.
//   record_output(cmd, slot)    after the renderer's commands in the same command buffer: what
//                               the target does with the colour image (readback, blit).
//   submitted(slot)             right after vkQueueSubmit2 (present).
//   deliver(slot, frame)        after the frame's fence: what record_output wrote is complete.
//                               Pixels read back stay valid until the slot is acquired again.
// Any of them may throw; the loop then waits for what it submitted before it is destroyed.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

namespace lambert {

class FrameImages;

// Semaphores of one frame's submission (none for headless targets).
struct FrameSync {
    VkSemaphore wait = VK_NULL_HANDLE;                       // e.g. a swapchain image's "acquired"
    VkPipelineStageFlags2 wait_stage = VK_PIPELINE_STAGE_2_NONE;
    VkSemaphore signal = VK_NULL_HANDLE;                     // e.g. the image's "ready to present"
};

class FrameTarget {
public:
    virtual ~FrameTarget() = default;

    virtual uint32_t slots() const = 0;
    virtual FrameImages* acquire(uint32_t slot, uint64_t frame, FrameSync& sync) = 0;
    virtual void record_output(VkCommandBuffer cmd, uint32_t slot) = 0;
    virtual void submitted(uint32_t slot) { (void)slot; }
    virtual void deliver(uint32_t slot, uint64_t frame) { (void)slot, (void)frame; }
};

}  // namespace lambert
