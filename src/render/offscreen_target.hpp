// OffscreenTarget: the headless FrameTarget (render/frame_target.hpp): a ring of slots, each
// with its own FrameImages whose colour image is read back to host memory, so that frame k+1
// can render while the pixels of frame k are still being read (e.g. encoded to PNG, see
// render/png_sink.hpp). HeadlessFrames below pairs one slot with its FrameLoop: render a frame,
// read its pixels.
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "image/image.hpp"
#include "math/camera.hpp"
#include "render/frame_images.hpp"
#include "render/frame_loop.hpp"
#include "render/frame_target.hpp"
#include "render/renderer.hpp"

namespace lambert {

namespace vk { class Context; }

class OffscreenTarget final : public FrameTarget {
public:
    static constexpr TargetFormat kFormat = FrameImages::kFormat;

    // Throws std::invalid_argument for a zero size or one above the device's limits, zero slots,
    // or a sample count the device cannot render (FrameImages). The Renderer drawing into it
    // must be made with format() and at least `slots` frame slots. `color`: 8-bit or float
    // colour (render/frame_images.hpp); read a float target with pixels_float(). `read_depth`:
    // the depth is read back too (depth_distances). `read_normals`: a normal attachment is
    // rendered and read back (normals).
    OffscreenTarget(const vk::Context& ctx, Extent extent, uint32_t slots = 1,
                    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT, ColorPrecision color = ColorPrecision::Unorm8,
                    bool read_depth = false, bool read_normals = false);

    // Readback on (the default): each frame ends with the copy of its colour image to the host.
    // Off: the frame ends with rendering (as a peer that draws into an off-screen framebuffer
    // does), and pixels() keeps what an earlier frame read back.
    void set_readback(bool on) { readback_ = on; }

    // After the fence of the frame last rendered into `slot` with readback: its pixels, valid
    // until the slot is acquired again. std::logic_error before any readback of the slot, or
    // for the other precision than the target's.
    ImageView8 pixels(uint32_t slot) const { return images_.at(slot).pixels(); }
    ImageViewF pixels_float(uint32_t slot) const { return images_.at(slot).pixels_float(); }
    ColorPrecision precision() const { return images_.front().precision(); }
    // With read_depth: FrameImages::depth_distances of the slot.
    const float* depth_distances(uint32_t slot) const { return images_.at(slot).depth_distances(); }
    bool reads_depth() const { return images_.front().reads_depth(); }
    // With read_normals: FrameImages::normals of the slot.
    const float* normals(uint32_t slot) const { return images_.at(slot).normals(); }
    bool reads_normals() const { return images_.front().reads_normals(); }
    Extent extent() const { return images_.front().extent(); }
    TargetFormat format() const { return images_.front().format(); }

    uint32_t slots() const override { return static_cast<uint32_t>(images_.size()); }
    FrameImages* acquire(uint32_t slot, uint64_t frame, FrameSync& sync) override;
    void record_output(VkCommandBuffer cmd, uint32_t slot) override;

private:
    std::vector<FrameImages> images_;
    bool readback_ = true;
};

// One OffscreenTarget slot and the FrameLoop over it: frames rendered one at a time, headless.
// A float target (ColorPrecision::Float32) is read with render_float / pixels_float:
//     HeadlessFrames frames(ctx, extent, VK_SAMPLE_COUNT_1_BIT, ColorPrecision::Float32);
//     Renderer renderer(ctx, frames.target().format());
//     renderer.set_scene(scene);
//     const ImageViewF linear = frames.render_float(renderer, scene.camera);
class HeadlessFrames {
public:
    HeadlessFrames(const vk::Context& ctx, Extent extent, VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT,
                   ColorPrecision color = ColorPrecision::Unorm8)
        : target_(ctx, extent, 1, samples, color), loop_(ctx, target_) {}

    // Renders one frame and waits for it; the pixels stay valid until the next frame. Needs
    // readback on. render/pixels for an 8-bit target, render_float/pixels_float for a float one
    // (the other is a std::logic_error).
    ImageView8 render(Renderer& renderer, const Camera& camera, FrameHook* hook = nullptr) {
        loop_.render(renderer, camera, hook);
        return target_.pixels(0);
    }
    ImageViewF render_float(Renderer& renderer, const Camera& camera, FrameHook* hook = nullptr) {
        loop_.render(renderer, camera, hook);
        return target_.pixels_float(0);
    }
    ImageView8 pixels() const { return target_.pixels(0); }
    ImageViewF pixels_float() const { return target_.pixels_float(0); }

    OffscreenTarget& target() { return target_; }
    FrameLoop& loop() { return loop_; }

private:
    OffscreenTarget target_;  // before loop_: the loop waits for its frames before the images go
    FrameLoop loop_;
};

}  // namespace lambert
