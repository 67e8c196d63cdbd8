// Swapchain: a presentable surface's images (FIFO, non-sRGB UNORM so the formula's values reach
// the screen unchanged), recreated on resize. It owns the surface.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/handle.hpp"

namespace lambert {

namespace vk { class Context; }

class Swapchain {
public:
    // Takes ownership of `surface`. Throws NoDeviceError when the queue cannot present to it.
    Swapchain(const vk::Context& ctx, VkSurfaceKHR surface);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    // (Re)creates the swapchain for a framebuffer of `width` x `height` (both > 0; the surface's
    // own current extent wins when it reports one). The device must be idle.
    void recreate(uint32_t width, uint32_t height);

    // The next image, signalling `acquired` when it may be written; nullopt when the swapchain is
    // out of date (the caller recreates it and skips the frame; `acquired` stays unsignalled).
    std::optional<uint32_t> acquire(VkSemaphore acquired);
    // Presents `image` after `ready` is signalled. false: out of date or suboptimal, recreate.
    bool present(uint32_t image, VkSemaphore ready);

    VkImage image(uint32_t i) const { return images_.at(i); }
    // One semaphore per image, for the submit that renders into it to signal before present
    // (per image, not per frame: an image's semaphore is free again once it is re-acquired).
    VkSemaphore ready_semaphore(uint32_t i) const { return ready_.at(i).get(); }
    VkExtent2D extent() const { return extent_; }
    VkFormat format() const { return format_; }

private:
    void destroy_swapchain();

    const vk::Context& ctx_;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkExtent2D extent_{};
    std::vector<VkImage> images_;
    std::vector<vk::UniqueSemaphore> ready_;
};

}  // namespace lambert
