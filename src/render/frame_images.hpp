// FrameImages: the images one frame renders into — colour R8G8B8A8_UNORM and depth D32 — and a
// host-visible buffer to read the colour back. Shared by every target: the headless
// OffscreenTarget reads them back, the viewer blits them to the swapchain (and reads them back
// for screenshots), so both show the same pixels from the same recording code.
#pragma once

#include <vulkan/vulkan.h>

#include "image/image.hpp"
#include "math/camera.hpp"
#include "render/renderer.hpp"
#include "vk/memory.hpp"

namespace lambert {

namespace vk { class Context; }

class FrameImages {
public:
    static constexpr TargetFormat kFormat{VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_D32_SFLOAT, VK_SAMPLE_COUNT_1_BIT};

    // Throws std::invalid_argument for a zero size or one above the device's limits, or a sample
    // count the device cannot render colour and depth with. With `samples` > 1 the frame renders
    // into multisampled colour and depth images and resolves (averages) into the single-sample
    // colour image that readback and blits use; the renderer must be made with format().
    FrameImages(const vk::Context& ctx, Extent extent, VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);

    // Records the frame: attachments to their layouts (old contents discarded), the renderer's
    // draws, then the colour image to TRANSFER_SRC_OPTIMAL for record_readback / blits.
    void record_render(VkCommandBuffer cmd, Renderer& renderer, uint32_t slot, const Camera& camera);
    // After record_render in the same command buffer: copy the colour image to the host buffer
    // and make it visible to host reads.
    void record_readback(VkCommandBuffer cmd);
    // After the fence of a submission that included record_readback: the pixels, valid until
    // the next readback is submitted.
    ImageView8 pixels() const;

    VkImage color_image() const { return color_.handle(); }
    Extent extent() const { return extent_; }
    // kFormat with this frame's sample count: what the Renderer drawing into it must use.
    TargetFormat format() const { return {kFormat.color, kFormat.depth, samples_}; }

private:
    const vk::Context& ctx_;
    Extent extent_;
    VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
    vk::Image color_;          // single-sample: rendered into (1x) or resolved into (MSAA)
    vk::Image msaa_color_;     // only with samples_ > 1
    vk::Image depth_;          // samples_ samples
    vk::Buffer readback_;  // created on the first record_readback
};

// Throws std::invalid_argument, naming the device's limit, for a zero size or one that the
// device cannot render (FrameImages checks this too; callers use it to refuse a size early).
void check_extent(const vk::Context& ctx, Extent extent);

// The sample counts the device renders both colour and depth attachments with (a mask of
// VkSampleCountFlagBits; 1 is always in it).
VkSampleCountFlags supported_sample_counts(const vk::Context& ctx);
// Throws std::invalid_argument naming the device and the counts it supports when `samples` is
// not one of them (FrameImages checks this too; callers use it to refuse --msaa early).
void check_samples(const vk::Context& ctx, VkSampleCountFlagBits samples);

}  // namespace lambert
