// OffscreenTarget: headless rendering into an R8G8B8A8_UNORM colour image plus depth, copied
// into a host-visible buffer after each frame.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

#include "image/image.hpp"
#include "math/camera.hpp"
#include "render/renderer.hpp"
#include "vk/handle.hpp"
#include "vk/memory.hpp"

namespace lambert {

namespace vk { class Context; }

class OffscreenTarget {
public:
    static constexpr TargetFormat kFormat{VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_D32_SFLOAT, VK_SAMPLE_COUNT_1_BIT};

    // Throws std::invalid_argument for a zero size or one above the device's limits.
    OffscreenTarget(const vk::Context& ctx, Extent extent);
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    // Renders one frame and waits for it. The returned view points into mapped memory and stays
    // valid until the next render() or the target's destruction.
    ImageView8 render(Renderer& renderer, const Camera& camera);

    Extent extent() const { return extent_; }

private:
    const vk::Context& ctx_;
    Extent extent_;
    vk::Image color_;
    vk::Image depth_;
    vk::Buffer readback_;
    vk::UniqueCommandPool pool_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    vk::UniqueFence fence_;
};

}  // namespace lambert
