// Image layout transitions.
#pragma once

#include <vulkan/vulkan.h>

namespace lambert::vk {

// Image layout transition with a synchronization2 barrier on the whole colour or depth image
// (mip 0, layer 0), recorded into `cmd`.
void image_barrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkPipelineStageFlags2 src_stage,
                   VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access,
                   VkImageLayout from, VkImageLayout to);

}  // namespace lambert::vk
