// FrameLoop: the one place where frames are begun, recorded, submitted and waited for, over any
// FrameTarget (render/frame_target.hpp): headless readback, PNG files, a window's swapchain.
// It owns one command buffer and one fence per slot of its target; frame f (counted from 0 by
// the loop) uses slot f % slots(), for the target's images and the Renderer's uniform buffer.
//
// A frame goes: submit() (wait for and deliver the slot's previous frame, target.acquire, record
// the Renderer's frame and target.record_output, vkQueueSubmit2, target.submitted), then wait()
// (its fence), then deliver() (target.deliver). run() drives a sequence of frames pipelined over
// the slots; the viewer calls submit() once a loop turn and never waits except for screenshots.
//
// A FrameHook sees each frame it was submitted with: the bench's timing (timestamp queries
// around the commands, CPU time from submit to fence), start-up marks, progress.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <vulkan/vulkan.h>

#include "math/camera.hpp"
#include "render/frame_target.hpp"
#include "vk/handle.hpp"

namespace lambert {

class Renderer;
namespace vk { class Context; }

// Per-frame callbacks, all on the loop's thread. The default of each does nothing. A hook may
// throw (the loop then behaves as for any other exception: frames in flight are waited for at
// destruction at the latest).
class FrameHook {
public:
    virtual ~FrameHook() = default;
    // First command after vkBeginCommandBuffer / last before vkEndCommandBuffer (after the
    // target's output).
    virtual void begin_commands(VkCommandBuffer cmd) { (void)cmd; }
    virtual void end_commands(VkCommandBuffer cmd) { (void)cmd; }
    // Just before vkQueueSubmit2 (the fence is already reset) / just after vkWaitForFences
    // returned for the frame (before the target has it).
    virtual void submitting(uint64_t frame) { (void)frame; }
    virtual void completed(uint64_t frame) { (void)frame; }
    // After FrameTarget::deliver returned for the frame.
    virtual void delivered(uint64_t frame) { (void)frame; }
};

// A sequence of frames for FrameLoop::run.
struct FrameSequence {
    uint32_t frames = 1;
    std::function<Camera(uint32_t k)> camera;  // camera of the k-th frame of the sequence
    // Polled before each frame is waited for; true stops the run: the frames in flight are
    // waited for and never delivered. Empty: never.
    std::function<bool()> cancelled;
    FrameHook* hook = nullptr;
};

struct SequenceResult {
    uint32_t delivered = 0;  // frames handed to the target, in order from the first
    bool cancelled = false;
};

class FrameLoop {
public:
    // `target` must outlive the loop; the Renderer drawn with must have at least
    // target.slots() frame slots.
    FrameLoop(const vk::Context& ctx, FrameTarget& target);
    ~FrameLoop();  // waits for frames still in flight (an exception may unwind past a submit)
    FrameLoop(const FrameLoop&) = delete;
    FrameLoop& operator=(const FrameLoop&) = delete;

    // Begins frame submitted(): waits for and delivers the slot's previous frame where that is
    // still outstanding, acquires the target's images, records the frame, submits it without
    // waiting. false: the target skipped it (nothing submitted, submitted() unchanged).
    bool submit(Renderer& renderer, const Camera& camera, FrameHook* hook = nullptr);
    // Waits for the fence of `frame` (nothing when it was waited for already) and returns its
    // slot. `frame` must still own its slot: submitted() - slots() <= frame < submitted().
    uint32_t wait(uint64_t frame);
    // wait(frame), then the target's deliver once per frame. Returns the slot.
    uint32_t deliver(uint64_t frame);
    // Waits for and delivers every frame still outstanding.
    void finish_all();

    // One frame: submit (the target must not skip it), wait, deliver. Returns the slot.
    uint32_t render(Renderer& renderer, const Camera& camera, FrameHook* hook = nullptr);

    // Frames submitted() ... + sequence.frames - 1, pipelined. With one slot: submit, wait,
    // deliver, frame by frame. With S > 1 slots: while frame k is waited for, frames k ..
    // k + S - 2 are in flight; once k is done, frame k + S - 1 is submitted, into the slot
    // frame k - 1 had (its acquire waits for the target to release it), and then k is
    // delivered. With three (a capture): two frames in flight while the older is waited for,
    // the third slot being delivered (encoded) one frame behind. The target must not skip
    // frames (std::logic_error).
    SequenceResult run(Renderer& renderer, const FrameSequence& sequence);

    uint64_t submitted() const { return submitted_; }
    uint32_t slots() const { return static_cast<uint32_t>(slots_.size()); }

private:
    struct Slot {
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        vk::UniqueFence fence;
        uint64_t frame = 0;          // the last frame submitted into this slot
        bool in_flight = false;      // submitted, fence not yet waited for
        bool undelivered = false;    // submitted, not yet delivered (nor abandoned)
        FrameHook* hook = nullptr;   // the hook it was submitted with
    };
    Slot& owner(uint64_t frame);
    void abandon_in_flight();

    const vk::Context& ctx_;
    FrameTarget& target_;
    vk::UniqueCommandPool pool_;
    std::vector<Slot> slots_;
    uint64_t submitted_ = 0;
};

}  // namespace lambert
