#include "render/offscreen_target.hpp"

#include <stdexcept>

namespace lambert {

OffscreenTarget::OffscreenTarget(const vk::Context& ctx, Extent extent, uint32_t slots, VkSampleCountFlagBits samples,
                                 ColorPrecision color, bool read_depth, bool read_normals) {
    if (slots == 0) throw std::invalid_argument("OffscreenTarget needs at least one slot");
    images_.reserve(slots);
    for (uint32_t i = 0; i < slots; ++i) images_.emplace_back(ctx, extent, samples, color, read_depth, /*readback_now=*/true, read_normals);
}

FrameImages* OffscreenTarget::acquire(uint32_t slot, uint64_t, FrameSync&) { return &images_.at(slot); }

void OffscreenTarget::record_output(VkCommandBuffer cmd, uint32_t slot) {
    if (readback_) images_.at(slot).record_readback(cmd);
}

}  // namespace lambert
