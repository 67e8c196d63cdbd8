// SwapchainPresenter: the FrameTarget (render/frame_target.hpp) of `lambert view`. Each slot has
// its own FrameImages, rendered as headless frames are, then blitted (a same-size copy that also
// reorders RGBA to the swapchain's channels) into the acquired swapchain image and presented.
// It owns the Swapchain. A skipped frame (swapchain out of date) or a failed present sets
// out_of_date(); the viewer then calls recreate().
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <vulkan/vulkan.h>

#include "render/frame_images.hpp"
#include "render/frame_target.hpp"
#include "viewer/swapchain.hpp"
#include "vk/handle.hpp"

namespace lambert {

namespace vk { class Context; }

class SwapchainPresenter final : public FrameTarget {
public:
    // Takes ownership of `surface` (see Swapchain). No images until the first recreate().
    // `samples` > 1: each slot's FrameImages render multisampled and resolve before the blit.
    SwapchainPresenter(const vk::Context& ctx, VkSurfaceKHR surface, uint32_t slots,
                       VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);

    // Waits for the device to be idle, then (re)creates the swapchain for a framebuffer of
    // `width` x `height` (both > 0) and every slot's images at its extent; clears out_of_date().
    void recreate(uint32_t width, uint32_t height);
    // The acquire of a frame found the swapchain out of date, or a present reported it out of
    // date or suboptimal.
    bool out_of_date() const { return out_of_date_; }

    // While on, frames also copy their colour image to the host (a screenshot): after a frame's
    // fence, images(slot).pixels() holds it. Off at first.
    void set_readback(bool on) { readback_ = on; }
    const FrameImages& images(uint32_t slot) const { return *slots_.at(slot).images; }
    VkExtent2D extent() const { return swapchain_.extent(); }

    uint32_t slots() const override { return static_cast<uint32_t>(slots_.size()); }
    // nullptr (skip) when the swapchain is out of date.
    FrameImages* acquire(uint32_t slot, uint64_t frame, FrameSync& sync) override;
    void record_output(VkCommandBuffer cmd, uint32_t slot) override;
    void submitted(uint32_t slot) override;  // presents

private:
    struct Slot {
        vk::UniqueSemaphore acquired;  // swapchain image available
        std::unique_ptr<FrameImages> images;
        uint32_t image = 0;            // the swapchain image acquired for the slot's frame
    };

    const vk::Context& ctx_;
    Swapchain swapchain_;
    std::vector<Slot> slots_;
    VkSampleCountFlagBits samples_;
    bool out_of_date_ = false;
    bool readback_ = false;
};

}  // namespace lambert
