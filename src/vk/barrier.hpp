// Image layout transitions.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

namespace lambert::vk {

// Image layout transition with a synchronization2 barrier on mip levels [base_level,
// base_level + levels) of layer 0 of a colour or depth image (by default mip 0 alone), recorded
// into `cmd`.
void image_barrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkPipelineStageFlags2 src_stage,
                   VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access,
                   VkImageLayout from, VkImageLayout to, uint32_t base_level = 0, uint32_t levels = 1);

}  // namespace lambert::vk
