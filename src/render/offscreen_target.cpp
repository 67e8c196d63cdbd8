#include "render/offscreen_target.hpp"

#include "vk/check.hpp"
#include "vk/context.hpp"

namespace lambert {

OffscreenTarget::OffscreenTarget(const vk::Context& ctx, Extent extent) : ctx_(ctx), images_(ctx, extent) {
    VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pi.queueFamilyIndex = ctx.queue_family();
    VkCommandPool pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateCommandPool(ctx.device(), &pi, nullptr, &pool));
    pool_ = vk::UniqueCommandPool(ctx.device(), pool);
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = pool;
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    VK_CHECK(vkAllocateCommandBuffers(ctx.device(), &ai, &cmd_));
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence = VK_NULL_HANDLE;
    VK_CHECK(vkCreateFence(ctx.device(), &fi, nullptr, &fence));
    fence_ = vk::UniqueFence(ctx.device(), fence);
}

ImageView8 OffscreenTarget::render(Renderer& renderer, const Camera& camera) {
    VK_CHECK(vkResetCommandBuffer(cmd_, 0));
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd_, &bi));
    images_.record_render(cmd_, renderer, 0, camera);
    images_.record_readback(cmd_);
    VK_CHECK(vkEndCommandBuffer(cmd_));

    VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cbi.commandBuffer = cmd_;
    VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &cbi;
    const VkFence fence = fence_.get();
    VK_CHECK(vkResetFences(ctx_.device(), 1, &fence));  // reset only now that a submit follows
    VK_CHECK(vkQueueSubmit2(ctx_.queue(), 1, &si, fence));
    VK_CHECK(vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
    return images_.pixels();
}

}  // namespace lambert
