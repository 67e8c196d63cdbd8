#include "render/frame_images.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "vk/barrier.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"

namespace lambert {

void check_extent(const vk::Context& ctx, Extent e) {
    const VkPhysicalDeviceLimits& lim = ctx.properties().limits;
    const uint32_t max_w = std::min(lim.maxImageDimension2D, lim.maxFramebufferWidth);
    const uint32_t max_h = std::min(lim.maxImageDimension2D, lim.maxFramebufferHeight);
    if (e.width == 0 || e.height == 0 || e.width > max_w || e.height > max_h)
        throw std::invalid_argument("image size " + std::to_string(e.width) + "x" + std::to_string(e.height) +
                                    " is outside 1x1.." + std::to_string(max_w) + "x" + std::to_string(max_h) +
                                    " (limit of " + ctx.properties().deviceName + ")");
}

namespace {

void check_format(const vk::Context& ctx, VkFormat format, VkFormatFeatureFlags need, const char* what) {
    VkFormatProperties p;
    vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), format, &p);
    if ((p.optimalTilingFeatures & need) != need)
        throw vk::NoDeviceError(std::string("the device cannot use the ") + what + " format lambert needs");
}

// The float colour format as a (multisampled) attachment: its own sample counts, which the
// framebuffer limits do not promise for every format.
void check_color_samples(const vk::Context& ctx, VkFormat format, VkSampleCountFlagBits samples,
                         const char* what = "float colour") {
    VkImageFormatProperties p{};
    const VkResult r = vkGetPhysicalDeviceImageFormatProperties(
        ctx.physical_device(), format, VK_IMAGE_TYPE_2D, VK_IMAGE_TILING_OPTIMAL,
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | (samples == VK_SAMPLE_COUNT_1_BIT ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0), 0, &p);
    if (r != VK_SUCCESS || (p.sampleCounts & samples) == 0)
        throw vk::NoDeviceError(std::string("the device cannot render ") + what + " with " +
                                std::to_string(unsigned(samples)) + " sample(s)");
}

}  // namespace

VkSampleCountFlags supported_sample_counts(const vk::Context& ctx) {
    const VkPhysicalDeviceLimits& lim = ctx.properties().limits;
    return lim.framebufferColorSampleCounts & lim.framebufferDepthSampleCounts;
}

void check_samples(const vk::Context& ctx, VkSampleCountFlagBits samples) {
    const VkSampleCountFlags supported = supported_sample_counts(ctx);
    if ((supported & samples) == 0 || (samples & (samples - 1)) != 0) {
        std::string list;
        for (uint32_t n = 1; n <= 64; n *= 2)
            if ((supported & n) != 0) list += (list.empty() ? "" : ", ") + std::to_string(n);
        throw std::invalid_argument(std::string(ctx.properties().deviceName) + " does not support " +
                                    std::to_string(unsigned(samples)) + "x multisampling; it supports " + list +
                                    " samples per pixel");
    }
}

FrameImages::FrameImages(const vk::Context& ctx, Extent extent, VkSampleCountFlagBits samples, ColorPrecision color,
                         bool read_depth, bool readback_now, bool read_normals)
    : ctx_(ctx), extent_(extent), samples_(samples), precision_(color), read_depth_(read_depth), read_normals_(read_normals) {
    check_extent(ctx, extent);
    check_samples(ctx, samples);
    const TargetFormat f = format();
    if (color == ColorPrecision::Float32) {
        // Float frames are read back, never blitted (the viewer shows 8-bit frames).
        check_format(ctx, f.color, VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT, "float colour");
        check_color_samples(ctx, f.color, samples);
    } else {
        check_format(ctx, f.color,
                     VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT | VK_FORMAT_FEATURE_BLIT_SRC_BIT,
                     "colour");
    }
    check_format(ctx, f.depth, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT, "depth");
    const VkExtent2D e{extent.width, extent.height};
    color_ = vk::Image(ctx, {f.color, e, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                             VK_IMAGE_ASPECT_COLOR_BIT, VK_SAMPLE_COUNT_1_BIT});
    const bool copy_depth = read_depth && samples == VK_SAMPLE_COUNT_1_BIT;
    if (read_depth)
        check_format(ctx, f.depth, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT,
                     "readable depth");
    const VkImageUsageFlags depth_usage =
        VkImageUsageFlags(VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT) |
        (copy_depth ? VkImageUsageFlags(VK_IMAGE_USAGE_TRANSFER_SRC_BIT) : VkImageUsageFlags(0));
    depth_ = vk::Image(ctx, {f.depth, e, depth_usage, VK_IMAGE_ASPECT_DEPTH_BIT, samples});
    if (read_depth && !copy_depth)
        depth_resolve_ = vk::Image(ctx, {f.depth, e, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                         VK_IMAGE_ASPECT_DEPTH_BIT, VK_SAMPLE_COUNT_1_BIT});
    if (samples != VK_SAMPLE_COUNT_1_BIT)
        msaa_color_ = vk::Image(ctx, {f.color, e, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, VK_IMAGE_ASPECT_COLOR_BIT,
                                      samples});
    if (read_normals) {
        check_format(ctx, kNormalFormat, VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT,
                     "normal channels'");
        check_color_samples(ctx, kNormalFormat, samples, "normal channels (R32G32B32A32_UINT)");
        normal_ = vk::Image(ctx, {kNormalFormat, e, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                  VK_IMAGE_ASPECT_COLOR_BIT, VK_SAMPLE_COUNT_1_BIT});
        if (samples != VK_SAMPLE_COUNT_1_BIT)
            msaa_normal_ = vk::Image(ctx, {kNormalFormat, e, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, VK_IMAGE_ASPECT_COLOR_BIT,
                                           samples});
    }
    if (readback_now) make_readback_buffers();
    populated_ = vk::PagePopulation(host_ranges());
}

std::vector<vk::HostRange> FrameImages::host_ranges() const {
    std::vector<vk::HostRange> out;
    for (const vk::HostRange r : {color_.host_range(), depth_.host_range(), msaa_color_.host_range(),
                                  depth_resolve_.host_range(), readback_.host_range(), depth_readback_.host_range(),
                                  normal_.host_range(), msaa_normal_.host_range(), normal_readback_.host_range()})
        if (r.data) out.push_back(r);
    return out;
}

void FrameImages::make_readback_buffers() {
    if (!readback_.handle())
        readback_ = vk::Buffer(ctx_, VkDeviceSize(bytes_per_pixel()) * extent_.width * extent_.height,
                               VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Read);
    if (read_depth_ && !depth_readback_.handle())
        depth_readback_ = vk::Buffer(ctx_, VkDeviceSize(4) * extent_.width * extent_.height,
                                     VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Read);
    if (read_normals_ && !normal_readback_.handle())
        normal_readback_ = vk::Buffer(ctx_, VkDeviceSize(16) * extent_.width * extent_.height,
                                      VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Read);
}

void FrameImages::record_render(VkCommandBuffer cmd, Renderer& renderer, uint32_t slot, const Camera& camera) {
    populated_.wait();  // the pages are there before the device writes them
    // The stored images keep their contents from the previous frame (the renderer clears and
    // renders only the rectangle that can change, render/render_area.hpp): after the first
    // frame they leave the layouts that frame left them in. The images that are not stored
    // (multisampled colour and normals, depth that is not read) are discarded. The source scopes
    // cover the previous frame's use of the same images (copy/blit out of colour, depth tests),
    // which fences already ordered; stating them keeps the layout transitions hazard-free for
    // synchronization validation too.
    const bool again = kept_.known;
    const VkImageLayout read_layout = again ? VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL : VK_IMAGE_LAYOUT_UNDEFINED;
    const VkAccessFlags2 read_access = again ? VK_ACCESS_2_TRANSFER_READ_BIT : 0;
    vk::image_barrier(cmd, color_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT,
                  read_access, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, read_layout,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    const VkPipelineStageFlags2 depth_src =
        VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT | (read_depth_ ? VK_PIPELINE_STAGE_2_COPY_BIT : VkPipelineStageFlags2(0));
    // Depth is stored only when it is read back: the single-sample depth itself, or its resolve.
    const bool depth_kept = read_depth_ && !depth_resolve_.handle();
    vk::image_barrier(cmd, depth_.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, depth_src, depth_kept ? read_access : 0,
                  VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                  depth_kept ? read_layout : VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    if (depth_resolve_.handle())  // written by the resolve (late fragment tests), read by the previous copy
        vk::image_barrier(cmd, depth_resolve_.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, depth_src, read_access,
                      VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                      read_layout, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    depth_camera_ = camera;
    if (read_normals_) {  // as the colour images: read by the previous frame's copy, or its resolve
        vk::image_barrier(cmd, normal_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, read_access,
                          VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                          VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, read_layout,
                          VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
        if (msaa_normal_.handle())
            vk::image_barrier(cmd, msaa_normal_.handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                              VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                              VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                              VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                              VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    }

    const VkExtent2D e{extent_.width, extent_.height};
    if (samples_ == VK_SAMPLE_COUNT_1_BIT) {
        Attachments a{color_.view(), depth_.view(), e, VK_NULL_HANDLE, samples_, read_depth_};
        a.normal = normal_.view();
        a.kept = &kept_;
        renderer.record(cmd, slot, camera, a);
    } else {
        // The multisampled colour image: written by the previous frame's rendering and read by
        // its resolve, both in the colour-attachment stage.
        vk::image_barrier(cmd, msaa_color_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                      VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
        Attachments a{msaa_color_.view(), depth_.view(), e, color_.view(), samples_, read_depth_, depth_resolve_.view()};
        a.normal = msaa_normal_.view();
        a.normal_resolve = normal_.view();
        a.kept = &kept_;
        renderer.record(cmd, slot, camera, a);
    }

    vk::image_barrier(cmd, color_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT,
                  VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                  VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    if (read_depth_)
        vk::image_barrier(cmd, depth_image(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                      VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                      VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    if (read_normals_)
        vk::image_barrier(cmd, normal_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                          VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
}

void FrameImages::record_readback(VkCommandBuffer cmd) {
    make_readback_buffers();
    recorded_readback_ = true;
    VkBufferImageCopy region{};
    region.bufferRowLength = 0;  // tightly packed: row pitch = bytes per pixel * width
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent_.width, extent_.height, 1};
    vkCmdCopyImageToBuffer(cmd, color_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.handle(), 1, &region);
    if (read_depth_) {
        region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};  // D32_SFLOAT: 4 bytes a texel
        vkCmdCopyImageToBuffer(cmd, depth_image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, depth_readback_.handle(), 1,
                               &region);
    }
    if (read_normals_) {
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        vkCmdCopyImageToBuffer(cmd, normal_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, normal_readback_.handle(), 1,
                               &region);
    }

    VkBufferMemoryBarrier2 host[3]{};
    for (VkBufferMemoryBarrier2& b : host) {
        b.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2;
        b.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
        b.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        b.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
        b.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
        b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        b.size = VK_WHOLE_SIZE;
    }
    host[0].buffer = readback_.handle();
    uint32_t buffers = 1;
    if (read_depth_) host[buffers++].buffer = depth_readback_.handle();
    if (read_normals_) host[buffers++].buffer = normal_readback_.handle();
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.bufferMemoryBarrierCount = buffers;
    dep.pBufferMemoryBarriers = host;
    vkCmdPipelineBarrier2(cmd, &dep);
}

const float* FrameImages::depth_distances() const {
    if (!read_depth_) throw std::logic_error("FrameImages::depth_distances of a frame made without read_depth");
    if (!recorded_readback_) throw std::logic_error("FrameImages::depth_distances before any readback");
    depth_readback_.invalidate();
    const auto* depth = static_cast<const float*>(depth_readback_.mapped());
    distances_.resize(std::size_t(extent_.width) * extent_.height);
    for (std::size_t i = 0; i < distances_.size(); ++i) distances_[i] = float(view_distance(depth_camera_, depth[i]));
    return distances_.data();
}

const float* FrameImages::normals() const {
    if (!read_normals_) throw std::logic_error("FrameImages::normals of a frame made without read_normals");
    if (!recorded_readback_) throw std::logic_error("FrameImages::normals before any readback");
    normal_readback_.invalidate();
    // The attachment holds the float bits (floatBitsToUint in shaders/lit.frag): the same bytes.
    static_assert(sizeof(float) == sizeof(uint32_t));
    return static_cast<const float*>(normal_readback_.mapped());
}

VkImage FrameImages::depth_image() const { return depth_resolve_.handle() ? depth_resolve_.handle() : depth_.handle(); }

ImageView8 FrameImages::pixels() const {
    if (!recorded_readback_) throw std::logic_error("FrameImages::pixels before any readback");
    if (precision_ == ColorPrecision::Float32) throw std::logic_error("FrameImages::pixels of a float frame (pixels_float)");
    readback_.invalidate();
    return {static_cast<const uint8_t*>(readback_.mapped()), extent_.width, extent_.height, 4 * std::size_t(extent_.width)};
}

ImageViewF FrameImages::pixels_float() const {
    if (!recorded_readback_) throw std::logic_error("FrameImages::pixels_float before any readback");
    if (precision_ != ColorPrecision::Float32) throw std::logic_error("FrameImages::pixels_float of an 8-bit frame (pixels)");
    readback_.invalidate();
    return {static_cast<const float*>(readback_.mapped()), extent_.width, extent_.height, 4 * std::size_t(extent_.width)};
}

}  // namespace lambert
