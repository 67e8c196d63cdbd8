#include "vk/commands.hpp"

#include "vk/check.hpp"
#include "vk/context.hpp"

namespace lambert::vk {

UniqueCommandPool create_command_pool(const Context& ctx) {
    VkCommandPoolCreateInfo info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    info.queueFamilyIndex = ctx.queue_family();
    VkCommandPool pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateCommandPool(ctx.device(), &info, nullptr, &pool));
    return UniqueCommandPool(ctx.device(), pool);
}

VkCommandBuffer allocate_command_buffer(const Context& ctx, VkCommandPool pool) {
    VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    info.commandPool = pool;
    info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    info.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VK_CHECK(vkAllocateCommandBuffers(ctx.device(), &info, &cmd));
    return cmd;
}

UniqueFence create_fence(const Context& ctx, bool signaled) {
    VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    if (signaled) info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    VkFence fence = VK_NULL_HANDLE;
    VK_CHECK(vkCreateFence(ctx.device(), &info, nullptr, &fence));
    return UniqueFence(ctx.device(), fence);
}

UniqueSemaphore create_semaphore(const Context& ctx) {
    VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore semaphore = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSemaphore(ctx.device(), &info, nullptr, &semaphore));
    return UniqueSemaphore(ctx.device(), semaphore);
}

}  // namespace lambert::vk
