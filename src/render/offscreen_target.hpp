// OffscreenTarget: headless rendering — FrameImages plus one command buffer and a fence; each
// render() records, submits and waits, then hands out the pixels.
#pragma once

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

    // Throws std::invalid_argument for a zero size or one above the device's limits.
    OffscreenTarget(const vk::Context& ctx, Extent extent);

    // Renders one frame and waits for it. The returned view points into mapped memory and stays
    // valid until the next render() or the target's destruction.
    ImageView8 render(Renderer& renderer, const Camera& camera);

    Extent extent() const { return images_.extent(); }

private:
    const vk::Context& ctx_;
    FrameImages images_;
    vk::UniqueCommandPool pool_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    vk::UniqueFence fence_;
};

}  // namespace lambert
