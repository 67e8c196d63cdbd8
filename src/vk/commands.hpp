// Small factories for command pools, command buffers, fences and semaphores, so that every
// target creates them the same way (and nobody re-types the create-info boilerplate).
#pragma once

#include <vulkan/vulkan.h>

#include "vk/handle.hpp"

namespace lambert::vk {

class Context;

// A pool on the context's queue family whose buffers can be reset one by one.
UniqueCommandPool create_command_pool(const Context& ctx);
// A primary command buffer, freed with its pool.
VkCommandBuffer allocate_command_buffer(const Context& ctx, VkCommandPool pool);
// `signaled`: create it signalled, as for a frame slot that has nothing in flight yet.
UniqueFence create_fence(const Context& ctx, bool signaled = false);
UniqueSemaphore create_semaphore(const Context& ctx);

}  // namespace lambert::vk
