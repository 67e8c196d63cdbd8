// Graphics pipelines for dynamic rendering (no render pass objects).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/handle.hpp"

namespace lambert::vk {

UniqueShaderModule create_shader_module(VkDevice device, std::span<const uint32_t> spirv);

struct VertexStream {  // one attribute per binding: binding == location
    uint32_t location;
    VkFormat format;
    uint32_t stride;
};

struct GraphicsPipelineDesc {
    std::span<const uint32_t> vertex_spirv;
    std::span<const uint32_t> fragment_spirv;
    std::vector<VertexStream> streams;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkFormat color_format = VK_FORMAT_UNDEFINED;
    VkFormat depth_format = VK_FORMAT_UNDEFINED;
    // A second colour attachment (location 1, no blending), or VK_FORMAT_UNDEFINED: none.
    VkFormat normal_format = VK_FORMAT_UNDEFINED;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    // Specialization constants for both stages: element i is the uint constant_id i.
    std::vector<uint32_t> specialization;
};

// Triangle lists, depth test LESS with writes, no blending. Dynamic state: viewport, scissor,
// cull mode and front face (set per draw: mirrored transforms flip the front face).
UniquePipeline create_graphics_pipeline(VkDevice device, const GraphicsPipelineDesc& desc);

}  // namespace lambert::vk
