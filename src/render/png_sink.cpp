#include "render/png_sink.hpp"

#include <utility>

#include "image/image_write.hpp"
#include "image/png_io.hpp"

namespace lambert {

PngSink::PngSink(const vk::Context& ctx, Extent extent, uint32_t slots, PathOf path_of, std::function<bool()> cancel,
                 VkSampleCountFlagBits samples, const OutputSpec& spec)
    : frames_(ctx, extent, slots, samples, spec.needs_float() ? ColorPrecision::Float32
                       : spec.srgb       ? ColorPrecision::Srgb8
                                         : ColorPrecision::Unorm8,
              spec.depth, spec.normals),
      path_of_(std::move(path_of)),
      cancel_(std::move(cancel)),
      spec_(spec) {
    if (slots > 1) queue_ = std::make_unique<PngQueue>(slots - 1);
}

PngSink::~PngSink() = default;

void PngSink::drain() {
    if (queue_) queue_->drain();
}

FrameImages* PngSink::acquire(uint32_t slot, uint64_t frame, FrameSync& sync) {
    // The slot held frame - slots: free once frames 0 .. frame - slots are written, i.e.
    // frame - slots + 1 jobs completed. (Waiting for one job fewer, as a first version did, let
    // a readback overwrite pixels the encoder could still be reading.)
    const uint32_t n = slots();
    if (queue_ && frame >= n) queue_->wait_completed(frame - n + 1);
    return frames_.acquire(slot, frame, sync);
}

FramePixels PngSink::pixels(uint32_t slot) const {
    FramePixels p;
    if (frames_.precision() == ColorPrecision::Float32)
        p.rgbaf = frames_.pixels_float(slot);
    else
        p.rgba8 = frames_.pixels(slot);
    if (frames_.reads_depth()) p.depth = frames_.depth_distances(slot);
    if (frames_.reads_normals()) p.normals = frames_.normals(slot);
    return p;
}

void PngSink::deliver(uint32_t slot, uint64_t frame) {
    if (path_of_(frame).empty()) return;  // compared only (render --ref without -o): nothing to write
    if (queue_) {
        queue_->push(pixels(slot), path_of_(frame), spec_);
        return;
    }
    if (cancel_ && cancel_()) throw WriteCancelled("cancelled before writing " + path_of_(frame).string());
    write_image(path_of_(frame), pixels(slot), spec_, cancel_);
}

}  // namespace lambert
