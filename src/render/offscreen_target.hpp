// OffscreenTarget: headless rendering into a small ring of slots, each with its own FrameImages,
// command buffer and fence, so that frame k+1 can render while the pixels of frame k are still
// being read (e.g. encoded to PNG). With one slot it is the plain render-and-wait target.
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "image/image.hpp"
#include "math/camera.hpp"
#include "render/frame_images.hpp"
#include "render/renderer.hpp"
#include "vk/handle.hpp"

namespace lambert {

namespace vk { class Context; }

class OffscreenTarget {
public:
    static constexpr TargetFormat kFormat = FrameImages::kFormat;

    // Throws std::invalid_argument for a zero size or one above the device's limits. The
    // Renderer used with it must have at least `slots` frame slots.
    OffscreenTarget(const vk::Context& ctx, Extent extent, uint32_t slots = 1);
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    // Records and submits one frame into `slot` without waiting. The caller guarantees that
    // nobody reads the slot's previous pixels any more.
    void submit(uint32_t slot, Renderer& renderer, const Camera& camera);
    // Waits for the slot's submission; the pixels stay valid until the slot is submitted again.
    ImageView8 wait(uint32_t slot);

    // submit(0) + wait(0).
    ImageView8 render(Renderer& renderer, const Camera& camera);

    Extent extent() const { return slots_.front().images.extent(); }
    uint32_t slots() const { return static_cast<uint32_t>(slots_.size()); }

private:
    struct Slot {
        explicit Slot(const vk::Context& ctx, Extent extent) : images(ctx, extent) {}
        FrameImages images;
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        vk::UniqueFence fence;
        bool pending = false;  // submitted, not yet waited for
    };

    const vk::Context& ctx_;
    vk::UniqueCommandPool pool_;
    std::vector<Slot> slots_;
};

}  // namespace lambert
