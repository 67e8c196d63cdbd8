// GpuTextures: a scene's texture images on the GPU, each uploaded once as VK_FORMAT_R8G8B8A8_SRGB
// (the sampler decodes sRGB to linear before filtering) with its full mip chain generated on
// upload by vkCmdBlitImage (linear filtering, which for an _SRGB format averages in linear
// space), where the format's features allow it; a sampler per distinct TextureSampler
// (anisotropic, up to 16x, for trilinear samplers when the device offers it); and one
// descriptor set (set LAMBERT_TEXTURE_SET) per texture, plus one of a 1x1 white texture for the
// draws that have none.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "scene/scene.hpp"
#include "vk/handle.hpp"
#include "vk/memory.hpp"

namespace lambert {

namespace vk { class Context; }

class GpuTextures {
public:
    // `layout`: the renderer's set layout of LAMBERT_TEXTURE_SET (one combined image sampler).
    // Uploads the images that some texture of `scene` uses; waits for the upload to finish.
    GpuTextures(const vk::Context& ctx, const Scene& scene, VkDescriptorSetLayout layout);

    // The set of Scene::textures[texture], or the white texture's for -1.
    VkDescriptorSet set(int32_t texture) const;
    // --explain lines: images, mip levels, bytes, filtering.
    const std::vector<std::string>& explain() const { return explain_; }
    // Bytes of image memory the textures hold, mip chains included (without the white texture).
    uint64_t image_bytes() const { return image_bytes_; }

private:
    std::vector<vk::Image> images_;  // [0]: white
    std::vector<vk::UniqueSampler> samplers_;
    vk::UniqueDescriptorPool pool_;
    std::vector<VkDescriptorSet> sets_;  // [0]: white, then one per texture
    std::vector<std::string> explain_;
    uint64_t image_bytes_ = 0;
};

// Mip levels of a full chain for a w x h image: floor(log2(max(w, h))) + 1.
uint32_t full_mip_levels(uint32_t w, uint32_t h);

}  // namespace lambert
