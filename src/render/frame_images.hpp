// FrameImages: the images one frame renders into — colour R8G8B8A8_UNORM (or, on request,
// R32G32B32A32_SFLOAT) and depth D32 — and a host-visible buffer to read the colour back. Shared by every target: the headless
// OffscreenTarget reads them back, the viewer blits them to the swapchain (and reads them back
// for screenshots), so both show the same pixels from the same recording code.
#pragma once

#include <vulkan/vulkan.h>

#include <vector>

#include "image/image.hpp"
#include "math/camera.hpp"
#include "render/renderer.hpp"
#include "vk/memory.hpp"

namespace lambert {

namespace vk { class Context; }

// What the colour target stores.
//  - Unorm8: R8G8B8A8_UNORM, what 8-bit PNGs hold: each value clamped to [0, 1] and rounded to
//    k/255 when written (per sample with MSAA, before the resolve averages them).
//  - Float32: R32G32B32A32_SFLOAT: the shaders' values as they are, linear, neither clamped nor
//    quantized (values above 1 and below 0 survive; the Gouraud vertex colours are not clamped
//    either, see shaders/lit.vert); with MSAA the resolve averages the float samples. For float
//    outputs (OpenEXR, 16-bit PNG) and for accuracy below one 8-bit step.
//  - Srgb8: R8G8B8A8_SRGB (`render --srgb`): each linear value clamped to [0, 1] and sRGB-encoded
//    when written (MSAA samples averaged in linear before the encoding); read back like Unorm8.
enum class ColorPrecision { Unorm8, Float32, Srgb8 };

class FrameImages {
public:
    static constexpr TargetFormat kFormat{VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_D32_SFLOAT, VK_SAMPLE_COUNT_1_BIT};
    static constexpr TargetFormat kFloatFormat{VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_D32_SFLOAT,
                                               VK_SAMPLE_COUNT_1_BIT};
    // The normal channels' attachment: the float bits of x, y, z (and 0) as integers, whose MSAA
    // resolve keeps sample 0 (shaders/interface.glsl, NORMAL_OUT).
    static constexpr VkFormat kNormalFormat = VK_FORMAT_R32G32B32A32_UINT;
    // The TargetFormat of a frame of this precision and sample count, with or without normal
    // channels (what its Renderer needs).
    static constexpr TargetFormat format_of(ColorPrecision color, VkSampleCountFlagBits samples, bool normals = false) {
        TargetFormat f = color == ColorPrecision::Float32 ? kFloatFormat : kFormat;
        if (color == ColorPrecision::Srgb8) f.color = VK_FORMAT_R8G8B8A8_SRGB;
        f.samples = samples;
        f.normal = normals ? kNormalFormat : VK_FORMAT_UNDEFINED;
        return f;
    }

    // Throws std::invalid_argument for a zero size or one above the device's limits, or a sample
    // count the device cannot render colour and depth with. With `samples` > 1 the frame renders
    // into multisampled colour and depth images and resolves (averages) into the single-sample
    // colour image that readback and blits use; the renderer must be made with format().
    // `color` picks the colour format (ColorPrecision); a device without the float format as a
    // colour attachment (with `samples`) is a vk::NoDeviceError.
    // `read_depth`: the depth buffer is kept and read back too (depth_distances; with MSAA,
    // sample 0 of each pixel, resolved into a single-sample image); otherwise it is never stored.
    // `readback_now`: the readback buffers are made now rather than at the first record_readback.
    // The memory of every image and buffer made here is backed with pages on a thread of its own
    // (vk::PagePopulation) while the caller goes on; record_render waits for it.
    // `read_normals`: a normal attachment is rendered and read back (normals(); the renderer must
    // have format().normal); otherwise there is none. A device that cannot render kNormalFormat
    // with `samples` is a vk::NoDeviceError.
    FrameImages(const vk::Context& ctx, Extent extent, VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT,
                ColorPrecision color = ColorPrecision::Unorm8, bool read_depth = false, bool readback_now = false,
                bool read_normals = false);

    // Records the frame: attachments to their layouts (the stored images keep their contents
    // after the first frame, Attachments::kept), the renderer's draws, then the colour image to
    // TRANSFER_SRC_OPTIMAL for record_readback / blits. Every recorded frame must be submitted,
    // in the order recorded (KeptContents); forget_contents() is for one that was not.
    void record_render(VkCommandBuffer cmd, Renderer& renderer, uint32_t slot, const Camera& camera);
    // The next record_render clears and renders the whole image.
    void forget_contents() { kept_.known = false; }
    // After record_render in the same command buffer: copy the colour image to the host buffer
    // and make it visible to host reads.
    void record_readback(VkCommandBuffer cmd);
    // After the fence of a submission that included record_readback: the pixels, valid until
    // the next readback is submitted. pixels() for Unorm8 frames, pixels_float() for Float32
    // ones; the other one is a std::logic_error.
    ImageView8 pixels() const;
    ImageViewF pixels_float() const;
    ColorPrecision precision() const { return precision_; }
    // With read_depth, after the same fence: per pixel (row-major, width a row) the distance along
    // the view axis of the nearest surface, from the reverse-Z depth and the camera of the frame
    // (math/camera.hpp view_distance): +infinity where nothing is drawn under an infinite far
    // plane, the far plane's distance under a finite one. Valid until the next call or readback.
    // A std::logic_error without read_depth.
    const float* depth_distances() const;
    bool reads_depth() const { return read_depth_; }
    // With read_normals, after the same fence: per pixel (row-major, width a row) four floats, the
    // unit world-space shading normal x, y, z and 0; all 0 where nothing is drawn. With MSAA the
    // normal of the surface covering sample 0. Valid until the next readback. A std::logic_error
    // without read_normals.
    const float* normals() const;
    bool reads_normals() const { return read_normals_; }

    // Waits until the pages of every image and buffer made at construction are backed (the first
    // record_render does too). host_ranges(): their memory as the host sees it, where it is
    // host-visible (colour, depth, MSAA colour, depth resolve, readback buffers, as made).
    void wait_populated() { populated_.wait(); }
    std::vector<vk::HostRange> host_ranges() const;

    VkImage color_image() const { return color_.handle(); }
    Extent extent() const { return extent_; }
    // The colour format with this frame's sample count: what the Renderer drawing into it must use.
    TargetFormat format() const { return format_of(precision_, samples_, read_normals_); }

private:
    uint32_t bytes_per_pixel() const { return precision_ == ColorPrecision::Float32 ? 16u : 4u; }
    void make_readback_buffers();  // the colour (and with read_depth the depth) readback, once
    VkImage depth_image() const;  // the single-sample depth that is read back

    const vk::Context& ctx_;
    Extent extent_;
    VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
    ColorPrecision precision_ = ColorPrecision::Unorm8;
    vk::Image color_;          // single-sample: rendered into (1x) or resolved into (MSAA)
    vk::Image msaa_color_;     // only with samples_ > 1
    vk::Image depth_;          // samples_ samples
    vk::Image depth_resolve_;  // read_depth_ with samples_ > 1: sample 0 of depth_
    KeptContents kept_;        // what the stored images hold between frames (Renderer::record)
    vk::Buffer readback_;  // created on the first record_readback, or with readback_now at construction
    bool recorded_readback_ = false;  // pixels() before any readback is a logic error
    bool read_depth_ = false;
    vk::Buffer depth_readback_;         // read_depth_: the depth values, 4 bytes a pixel
    Camera depth_camera_;               // the camera of the frame last recorded (its planes)
    mutable std::vector<float> distances_;
    bool read_normals_ = false;
    vk::Image normal_;          // read_normals_: single-sample, rendered into (1x) or resolved into (MSAA)
    vk::Image msaa_normal_;     // read_normals_ with samples_ > 1
    vk::Buffer normal_readback_;  // read_normals_: 16 bytes a pixel
    vk::PagePopulation populated_;      // last: joined before the memory above goes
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
