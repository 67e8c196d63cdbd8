// PngSink: the FrameTarget (render/frame_target.hpp) that writes each frame as an image file
// (PNG, or any format of image/output_format.hpp; the name is historical): the one frame of
// `lambert render`, or the numbered sequence of `render --frames N` pipelined over
// several slots (render/capture.hpp). The frames are rendered and read back by an
// OffscreenTarget; the sink decides when a slot's pixels are free again.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>

#include "image/output_format.hpp"
#include "image/png_queue.hpp"
#include "math/camera.hpp"
#include "render/offscreen_target.hpp"

namespace lambert {

namespace vk { class Context; }

class PngSink final : public FrameTarget {
public:
    // The file of frame f, f counted from 0 by the sink's FrameLoop (one loop per sink); an empty
    // path: the frame is rendered and read back (pixels()) but not written.
    using PathOf = std::function<std::filesystem::path(uint64_t frame)>;

    // One slot: a frame is written when the loop delivers it, on the loop's thread (write_png):
    // `cancel` is polled just before and while writing; when it returns true nothing is left and
    // WriteCancelled is thrown. Several slots: frames are written in order on a worker thread
    // (PngQueue, at most slots - 1 waiting), reading the slot's mapped pixels directly (no
    // copy); the slot of frame f is acquired again, for frame f + slots, only once the worker
    // has written frame f. `cancel` is not used then (FrameSequence::cancelled stops between
    // frames). Write errors are ImageFileError (rethrown on the loop's thread). `samples` > 1:
    // the frames render multisampled and are resolved before readback (FrameImages); the
    // Renderer must be made with format(). `spec`: the file format (write_image); every format
    // but 8-bit PNG renders into the float target (format() says which).
    PngSink(const vk::Context& ctx, Extent extent, uint32_t slots, PathOf path_of, std::function<bool()> cancel = {},
            VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT, const OutputSpec& spec = {});
    ~PngSink() override;  // writes what is queued (errors dropped), then joins the worker

    // Waits until every delivered frame is written; rethrows the first write error.
    void drain();

    TargetFormat format() const { return frames_.format(); }
    const OutputSpec& spec() const { return spec_; }
    // The pixels of the frame last delivered from `slot`, as written (valid as OffscreenTarget's).
    FramePixels pixels(uint32_t slot) const;

    uint32_t slots() const override { return frames_.slots(); }
    FrameImages* acquire(uint32_t slot, uint64_t frame, FrameSync& sync) override;
    void record_output(VkCommandBuffer cmd, uint32_t slot) override { frames_.record_output(cmd, slot); }
    void deliver(uint32_t slot, uint64_t frame) override;

private:
    OffscreenTarget frames_;
    PathOf path_of_;
    std::function<bool()> cancel_;
    OutputSpec spec_;
    std::unique_ptr<PngQueue> queue_;  // several slots only; after frames_: drained before the images go
};

}  // namespace lambert
