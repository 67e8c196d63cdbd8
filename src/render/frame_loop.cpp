#include "render/frame_loop.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "render/frame_images.hpp"
#include "render/renderer.hpp"
#include "vk/check.hpp"
#include "vk/commands.hpp"
#include "vk/context.hpp"

namespace lambert {

FrameLoop::FrameLoop(const vk::Context& ctx, FrameTarget& target)
    : ctx_(ctx), target_(target), pool_(vk::create_command_pool(ctx)) {
    const uint32_t n = target.slots();
    if (n == 0) throw std::invalid_argument("FrameLoop: the target has no slots");
    slots_.resize(n);
    for (Slot& s : slots_) {
        s.cmd = vk::allocate_command_buffer(ctx, pool_.get());
        s.fence = vk::create_fence(ctx);
    }
}

FrameLoop::~FrameLoop() {
    // The command buffers (freed with the pool) and whatever the target owns must be idle.
    for (Slot& s : slots_)
        if (s.in_flight) {
            const VkFence f = s.fence.get();
            vkWaitForFences(ctx_.device(), 1, &f, VK_TRUE, UINT64_MAX);
        }
}

FrameLoop::Slot& FrameLoop::owner(uint64_t frame) {
    Slot& s = slots_[frame % slots_.size()];
    if (frame >= submitted_ || s.frame != frame)
        throw std::logic_error("FrameLoop: frame " + std::to_string(frame) + " is not in its slot");
    return s;
}

bool FrameLoop::submit(Renderer& renderer, const Camera& camera, FrameHook* hook) {
    const uint32_t index = static_cast<uint32_t>(submitted_ % slots_.size());
    Slot& s = slots_[index];
    if (s.undelivered) deliver(s.frame);  // waits for it first
    FrameSync sync;
    FrameImages* images = target_.acquire(index, submitted_, sync);
    if (!images) return false;

    VK_CHECK(vkResetCommandBuffer(s.cmd, 0));
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(s.cmd, &bi));
    if (hook) hook->begin_commands(s.cmd);
    // A frame recorded but not submitted must not count as the images' contents (KeptContents).
    try {
        images->record_render(s.cmd, renderer, index, camera);
        target_.record_output(s.cmd, index);
        if (hook) hook->end_commands(s.cmd);
        VK_CHECK(vkEndCommandBuffer(s.cmd));

        VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
        wait.semaphore = sync.wait;
        wait.stageMask = sync.wait_stage;
        VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
        signal.semaphore = sync.signal;
        signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
        VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
        cbi.commandBuffer = s.cmd;
        VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
        si.waitSemaphoreInfoCount = sync.wait ? 1 : 0;
        si.pWaitSemaphoreInfos = &wait;
        si.commandBufferInfoCount = 1;
        si.pCommandBufferInfos = &cbi;
        si.signalSemaphoreInfoCount = sync.signal ? 1 : 0;
        si.pSignalSemaphoreInfos = &signal;
        const VkFence fence = s.fence.get();
        VK_CHECK(vkResetFences(ctx_.device(), 1, &fence));  // reset only now that a submit follows
        if (hook) hook->submitting(submitted_);
        VK_CHECK(vkQueueSubmit2(ctx_.queue(), 1, &si, fence));
    } catch (...) {
        images->forget_contents();
        throw;
    }
    s.frame = submitted_++;
    s.in_flight = s.undelivered = true;
    s.hook = hook;
    target_.submitted(index);
    return true;
}

uint32_t FrameLoop::wait(uint64_t frame) {
    Slot& s = owner(frame);
    if (s.in_flight) {
        const VkFence fence = s.fence.get();
        VK_CHECK(vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
        s.in_flight = false;
        if (s.hook) s.hook->completed(frame);
    }
    return static_cast<uint32_t>(frame % slots_.size());
}

uint32_t FrameLoop::deliver(uint64_t frame) {
    const uint32_t index = wait(frame);
    Slot& s = slots_[index];
    if (s.undelivered) {
        s.undelivered = false;  // once, even when the target throws
        target_.deliver(index, frame);
        if (s.hook) s.hook->delivered(frame);
    }
    return index;
}

void FrameLoop::finish_all() {
    const uint64_t first = submitted_ > slots_.size() ? submitted_ - slots_.size() : 0;
    for (uint64_t f = first; f < submitted_; ++f)
        if (slots_[f % slots_.size()].undelivered) deliver(f);
}

void FrameLoop::abandon_in_flight() {
    for (Slot& s : slots_) {
        if (s.in_flight) {
            const VkFence fence = s.fence.get();
            VK_CHECK(vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
            s.in_flight = false;
        }
        s.undelivered = false;
    }
}

uint32_t FrameLoop::render(Renderer& renderer, const Camera& camera, FrameHook* hook) {
    if (!submit(renderer, camera, hook)) throw std::logic_error("FrameLoop::render: the target skipped the frame");
    return deliver(submitted_ - 1);
}

SequenceResult FrameLoop::run(Renderer& renderer, const FrameSequence& sequence) {
    SequenceResult result;
    const uint64_t first = submitted_;
    const uint64_t end = first + sequence.frames;
    const uint64_t ahead = slots_.size() - 1;                      // submitted once frame k is done
    const uint64_t while_waiting = std::max<uint64_t>(ahead, 1);  // in flight while k renders
    auto submit_until = [&](uint64_t limit) {
        while (submitted_ < std::min(limit, end))
            if (!submit(renderer, sequence.camera(static_cast<uint32_t>(submitted_ - first)), sequence.hook))
                throw std::logic_error("FrameLoop::run: the target skipped a frame");
    };
    for (uint64_t k = first; k < end; ++k) {
        if (sequence.cancelled && sequence.cancelled()) {
            abandon_in_flight();
            result.cancelled = true;
            break;
        }
        submit_until(k + while_waiting);
        wait(k);
        // With more than two slots, frame k + 1 was queued before this wait, so the device goes
        // on to it the moment k is done, without a round trip through this thread. Frame
        // k + ahead takes the slot of frame k - 1, which the target has had the whole of frame
        // k's rendering to release (a PngSink: to encode).
        submit_until(k + ahead + 1);
        deliver(k);
        ++result.delivered;
    }
    return result;
}

}  // namespace lambert
