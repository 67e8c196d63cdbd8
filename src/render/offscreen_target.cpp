#include "render/offscreen_target.hpp"

#include <stdexcept>

#include "vk/check.hpp"
#include "vk/commands.hpp"
#include "vk/context.hpp"

namespace lambert {

OffscreenTarget::OffscreenTarget(const vk::Context& ctx, Extent extent, uint32_t slots)
    : ctx_(ctx), pool_(vk::create_command_pool(ctx)) {
    if (slots == 0) throw std::invalid_argument("OffscreenTarget needs at least one slot");
    slots_.reserve(slots);
    for (uint32_t i = 0; i < slots; ++i) {
        Slot& s = slots_.emplace_back(ctx, extent);
        s.cmd = vk::allocate_command_buffer(ctx, pool_.get());
        s.fence = vk::create_fence(ctx);
    }
}

OffscreenTarget::~OffscreenTarget() {
    // A frame may still be in flight when an exception unwinds past a submit.
    for (Slot& s : slots_)
        if (s.pending) {
            const VkFence f = s.fence.get();
            vkWaitForFences(ctx_.device(), 1, &f, VK_TRUE, UINT64_MAX);
        }
}

void OffscreenTarget::submit(uint32_t slot, Renderer& renderer, const Camera& camera) {
    Slot& s = slots_.at(slot);
    if (s.pending) wait(slot);
    VK_CHECK(vkResetCommandBuffer(s.cmd, 0));
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(s.cmd, &bi));
    s.images.record_render(s.cmd, renderer, slot, camera);
    s.images.record_readback(s.cmd);
    VK_CHECK(vkEndCommandBuffer(s.cmd));

    VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cbi.commandBuffer = s.cmd;
    VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &cbi;
    const VkFence fence = s.fence.get();
    VK_CHECK(vkResetFences(ctx_.device(), 1, &fence));  // reset only now that a submit follows
    VK_CHECK(vkQueueSubmit2(ctx_.queue(), 1, &si, fence));
    s.pending = true;
}

ImageView8 OffscreenTarget::wait(uint32_t slot) {
    Slot& s = slots_.at(slot);
    if (s.pending) {
        const VkFence fence = s.fence.get();
        VK_CHECK(vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
        s.pending = false;
    }
    return s.images.pixels();
}

ImageView8 OffscreenTarget::render(Renderer& renderer, const Camera& camera) {
    submit(0, renderer, camera);
    return wait(0);
}

}  // namespace lambert
