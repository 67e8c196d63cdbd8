#include "viewer/swapchain_presenter.hpp"

#include <stdexcept>

#include "vk/barrier.hpp"
#include "vk/check.hpp"
#include "vk/commands.hpp"
#include "vk/context.hpp"

namespace lambert {

SwapchainPresenter::SwapchainPresenter(const vk::Context& ctx, VkSurfaceKHR surface, uint32_t slots,
                                       VkSampleCountFlagBits samples)
    : ctx_(ctx), swapchain_(ctx, surface), samples_(samples) {
    if (slots == 0) throw std::invalid_argument("SwapchainPresenter needs at least one slot");
    slots_.resize(slots);
    for (Slot& s : slots_) s.acquired = vk::create_semaphore(ctx);
}

void SwapchainPresenter::recreate(uint32_t width, uint32_t height) {
    VK_CHECK(vkDeviceWaitIdle(ctx_.device()));
    swapchain_.recreate(width, height);
    const VkExtent2D e = swapchain_.extent();
    for (Slot& s : slots_) s.images = std::make_unique<FrameImages>(ctx_, Extent{e.width, e.height}, samples_);
    out_of_date_ = false;
}

FrameImages* SwapchainPresenter::acquire(uint32_t slot, uint64_t, FrameSync& sync) {
    Slot& s = slots_.at(slot);
    if (!s.images) throw std::logic_error("SwapchainPresenter: a frame before the first recreate()");
    const std::optional<uint32_t> image = swapchain_.acquire(s.acquired.get());
    if (!image) {
        out_of_date_ = true;
        return nullptr;
    }
    s.image = *image;
    // The acquire semaphore is waited on at the blit stage: the first barrier's source scope
    // chains to it.
    sync.wait = s.acquired.get();
    sync.wait_stage = VK_PIPELINE_STAGE_2_BLIT_BIT;
    sync.signal = swapchain_.ready_semaphore(*image);
    return s.images.get();
}

void SwapchainPresenter::record_output(VkCommandBuffer cmd, uint32_t slot) {
    Slot& s = slots_.at(slot);
    if (readback_) s.images->record_readback(cmd);

    const VkImage target = swapchain_.image(s.image);
    vk::image_barrier(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT, 0, VK_PIPELINE_STAGE_2_BLIT_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    const Extent e = s.images->extent();
    VkImageBlit region{};
    region.srcSubresource = region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.srcOffsets[1] = region.dstOffsets[1] = {int32_t(e.width), int32_t(e.height), 1};
    // Same size, so this is a copy that also converts RGBA to the swapchain's channel order.
    vkCmdBlitImage(cmd, s.images->color_image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region, VK_FILTER_NEAREST);
    vk::image_barrier(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_NONE, 0, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
}

void SwapchainPresenter::submitted(uint32_t slot) {
    const uint32_t image = slots_.at(slot).image;
    if (!swapchain_.present(image, swapchain_.ready_semaphore(image))) out_of_date_ = true;
}

}  // namespace lambert
