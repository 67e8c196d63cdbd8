#include "render/gpu_textures.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <map>

#include "render/gpu_interface.hpp"
#include "vk/barrier.hpp"
#include "vk/check.hpp"
#include "vk/commands.hpp"
#include "vk/context.hpp"

namespace lambert {

uint32_t full_mip_levels(uint32_t w, uint32_t h) {
    uint32_t levels = 1;
    for (uint32_t side = std::max(w, h); side > 1; side >>= 1) ++levels;
    return levels;
}

namespace {

// A transition of mip levels [level, level + levels) of a colour image.
void barrier(VkCommandBuffer cmd, VkImage image, uint32_t level, uint32_t levels, VkPipelineStageFlags2 src_stage,
             VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access, VkImageLayout from,
             VkImageLayout to) {
    vk::image_barrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, src_stage, src_access, dst_stage, dst_access, from, to, level,
                      levels);
}

VkFilter filter(TextureFilter f) { return f == TextureFilter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR; }

VkSamplerAddressMode address(TextureWrap w) {
    switch (w) {
        case TextureWrap::ClampToEdge: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        case TextureWrap::MirroredRepeat: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
        default: return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    }
}

// Whether the device's anisotropic filter is used: where it offers samplerAnisotropy, except on a
// CPU device. lavapipe (Mesa 22.3) offers it, but its anisotropic path is wrong even where the
// texture is magnified and every filter must reduce to bilinear: measured up to 191 of 255 off the
// bilinear texel lookup on a repeated texture (tests/test_textures.cpp's quad, docs/models.md);
// head on at one texel per pixel, where every filter must return the texel, 59 off
// (tests/test_texture_filters.cpp, which fails once the driver is fixed); and on bench accuracy's
// grazing floors further from the footprint reference than trilinear at every angle, with the
// same pixels at 2x and 16x, at several times trilinear's frame time (docs/accuracy-guide.md).
bool device_anisotropy(const vk::Context& ctx) {
    return ctx.sampler_anisotropy() && ctx.properties().deviceType != VK_PHYSICAL_DEVICE_TYPE_CPU;
}

// The sampler's maxAnisotropy, 0 for none. lambert's choice (TextureSampler::anisotropy 0) goes
// with trilinear minification only: a sampler that asks for nearest texels or no mipmaps gets
// exactly that. An explicit value above 1 (the accuracy bench) is used wherever the device
// offers samplerAnisotropy, CPU devices included.
float anisotropy(const vk::Context& ctx, const TextureSampler& s) {
    const float limit = ctx.properties().limits.maxSamplerAnisotropy;
    if (!ctx.sampler_anisotropy() || s.anisotropy == 1.0f) return 0.0f;
    if (s.anisotropy > 1.0f) return std::min(s.anisotropy, limit);
    const bool trilinear = s.mipmaps && s.min == TextureFilter::Linear && s.mip == TextureFilter::Linear;
    return device_anisotropy(ctx) && trilinear ? std::min(16.0f, limit) : 0.0f;
}

vk::UniqueSampler make_sampler(const vk::Context& ctx, const TextureSampler& s) {
    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    si.magFilter = filter(s.mag);
    si.minFilter = filter(s.min);
    si.mipmapMode = s.mipmaps && s.mip == TextureFilter::Linear ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
    si.addressModeU = address(s.wrap_u);
    si.addressModeV = address(s.wrap_v);
    si.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    si.minLod = 0.0f;
    // Without mipmaps, GL's NEAREST / LINEAR minification: maxLod 0.25 keeps level 0 and leaves
    // the magnification / minification choice to the unclamped level of detail (Vulkan's note).
    si.maxLod = s.mipmaps ? VK_LOD_CLAMP_NONE : 0.25f;
    if (const float a = anisotropy(ctx, s); a > 1.0f) {
        si.anisotropyEnable = VK_TRUE;
        si.maxAnisotropy = a;
    }
    VkSampler sampler = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSampler(ctx.device(), &si, nullptr, &sampler));
    return vk::UniqueSampler(ctx.device(), sampler);
}

}  // namespace

GpuTextures::GpuTextures(const vk::Context& ctx, const Scene& scene, VkDescriptorSetLayout layout) {
    const VkDevice dev = ctx.device();
    VkFormatProperties fp{};
    vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), VK_FORMAT_R8G8B8A8_SRGB, &fp);
    const VkFormatFeatureFlags blit = VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT |
                                      VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
    const bool mipmaps = (fp.optimalTilingFeatures & blit) == blit;

    // The images some texture samples (index 0 is the white one), in one staging buffer.
    static const RgbaImage kWhite{1, 1, {255, 255, 255, 255}};
    std::vector<const RgbaImage*> sources{&kWhite};
    std::map<uint32_t, uint32_t> slot;  // Scene::images index -> images_ index
    for (const Texture& t : scene.textures)
        if (t.image < scene.images.size() && !slot.count(t.image)) {
            slot[t.image] = static_cast<uint32_t>(sources.size());
            sources.push_back(scene.images[t.image].pixels.get());
        }
    VkDeviceSize staging_bytes = 0;
    for (const RgbaImage* img : sources) staging_bytes += img->pixels.size();
    vk::Buffer staging(ctx, staging_bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::HostAccess::Write);

    vk::UniqueCommandPool pool = vk::create_command_pool(ctx);
    VkCommandBuffer cmd = vk::allocate_command_buffer(ctx, pool.get());
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    VkDeviceSize offset = 0;
    uint32_t max_levels = 1;
    for (std::size_t i = 0; i < sources.size(); ++i) {
        const RgbaImage& src = *sources[i];
        std::memcpy(static_cast<uint8_t*>(staging.mapped()) + offset, src.pixels.data(), src.pixels.size());
        vk::ImageDesc d;
        d.format = VK_FORMAT_R8G8B8A8_SRGB;
        d.extent = {src.width, src.height};
        d.mip_levels = mipmaps ? full_mip_levels(src.width, src.height) : 1;
        d.usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
        images_.emplace_back(ctx, d);
        const VkImage image = images_.back().handle();
        const uint32_t levels = d.mip_levels;
        max_levels = std::max(max_levels, levels);
        if (i > 0)
            for (uint32_t l = 0; l < levels; ++l)
                image_bytes_ += 4ull * std::max(1u, src.width >> l) * std::max(1u, src.height >> l);
        barrier(cmd, image, 0, levels, VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        VkBufferImageCopy copy{};
        copy.bufferOffset = offset;
        copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        copy.imageExtent = {src.width, src.height, 1};
        vkCmdCopyBufferToImage(cmd, staging.handle(), image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
        // Each level from the one above it, halved (rounded down, at least 1) with a linear blit.
        for (uint32_t l = 1; l < levels; ++l) {
            barrier(cmd, image, l - 1, 1, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
            VkImageBlit b{};
            b.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l - 1, 0, 1};
            b.srcOffsets[1] = {int32_t(std::max(1u, src.width >> (l - 1))), int32_t(std::max(1u, src.height >> (l - 1))), 1};
            b.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, 0, 1};
            b.dstOffsets[1] = {int32_t(std::max(1u, src.width >> l)), int32_t(std::max(1u, src.height >> l)), 1};
            vkCmdBlitImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &b,
                           VK_FILTER_LINEAR);
        }
        if (levels > 1)
            barrier(cmd, image, 0, levels - 1, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                    VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        barrier(cmd, image, levels - 1, 1, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        offset += src.pixels.size();
    }
    staging.flush();
    VK_CHECK(vkEndCommandBuffer(cmd));
    vk::UniqueFence fence = vk::create_fence(ctx);
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    VK_CHECK(vkQueueSubmit(ctx.queue(), 1, &submit, fence.get()));
    const VkFence done = fence.get();
    VK_CHECK(vkWaitForFences(dev, 1, &done, VK_TRUE, std::numeric_limits<uint64_t>::max()));

    // Samplers (one per distinct TextureSampler; [0] the white texture's default) and sets.
    std::vector<TextureSampler> kinds{TextureSampler{}};
    std::vector<uint32_t> sampler_of{0};  // per set
    std::vector<uint32_t> image_of{0};
    for (const Texture& t : scene.textures) {
        const auto it = std::find(kinds.begin(), kinds.end(), t.sampler);
        sampler_of.push_back(static_cast<uint32_t>(it - kinds.begin()));
        if (it == kinds.end()) kinds.push_back(t.sampler);
        image_of.push_back(t.image < scene.images.size() ? slot.at(t.image) : 0);
    }
    for (const TextureSampler& k : kinds) samplers_.push_back(make_sampler(ctx, k));

    const auto n = static_cast<uint32_t>(image_of.size());
    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, n};
    VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pi.maxSets = n;
    pi.poolSizeCount = 1;
    pi.pPoolSizes = &size;
    VkDescriptorPool raw_pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateDescriptorPool(dev, &pi, nullptr, &raw_pool));
    pool_ = vk::UniqueDescriptorPool(dev, raw_pool);
    sets_.resize(n);
    const std::vector<VkDescriptorSetLayout> layouts(n, layout);
    VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    ai.descriptorPool = raw_pool;
    ai.descriptorSetCount = n;
    ai.pSetLayouts = layouts.data();
    VK_CHECK(vkAllocateDescriptorSets(dev, &ai, sets_.data()));
    std::vector<VkDescriptorImageInfo> infos(n);
    std::vector<VkWriteDescriptorSet> writes(n, VkWriteDescriptorSet{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET});
    for (uint32_t i = 0; i < n; ++i) {
        infos[i] = {samplers_[sampler_of[i]].get(), images_[image_of[i]].view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        writes[i].dstSet = sets_[i];
        writes[i].dstBinding = LAMBERT_BASE_TEXTURE_BINDING;
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[i].pImageInfo = &infos[i];
    }
    vkUpdateDescriptorSets(dev, n, writes.data(), 0, nullptr);

    float most_aniso = 0.0f;
    for (const TextureSampler& k : kinds) most_aniso = std::max(most_aniso, anisotropy(ctx, k));
    const bool any_aniso = most_aniso > 1.0f;
    explain_.push_back("  textures: " + std::to_string(scene.textures.size()) + " using " + std::to_string(sources.size() - 1) +
                       " images, R8G8B8A8_SRGB, " + std::to_string(image_bytes_) + " bytes with mipmaps");
    explain_.push_back(std::string("  mipmaps: ") + (mipmaps ? "generated on upload by linear blits (up to " +
                                                                   std::to_string(max_levels) + " levels)"
                                                             : "none: the device cannot blit-filter R8G8B8A8_SRGB"));
    explain_.push_back(std::string("  anisotropic filtering: ") +
                       (any_aniso ? "on, up to " + std::to_string(int(most_aniso)) + "x, for trilinear samplers"
                        : device_anisotropy(ctx)   ? "off: no trilinear sampler"
                        : ctx.sampler_anisotropy() ? "off: a CPU device's (lavapipe's) anisotropic filter is wrong under magnification"
                                                   : "off: the device does not offer it"));
}

VkDescriptorSet GpuTextures::set(int32_t texture) const {
    const std::size_t i = texture < 0 ? 0 : std::size_t(texture) + 1;
    return i < sets_.size() ? sets_[i] : sets_[0];
}

}  // namespace lambert
