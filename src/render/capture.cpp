#include "render/capture.hpp"

#include <chrono>
#include <numbers>

#include "render/frame_loop.hpp"
#include "render/png_sink.hpp"

namespace lambert {

namespace {

// Reports each frame once the sink has queued it.
class Progress final : public FrameHook {
public:
    explicit Progress(const CaptureOptions& o) : report_(o.progress), total_(o.frames) {}
    void delivered(uint64_t frame) override { report_(static_cast<uint32_t>(frame), total_); }

private:
    const std::function<void(uint32_t, uint32_t)>& report_;
    uint32_t total_;
};

}  // namespace

CaptureStats capture_frames(const vk::Context& ctx, Renderer& renderer, const Camera& camera, Extent extent,
                            const OutputName& output, const CaptureOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const uint32_t n = options.frames;
    PngSink sink(ctx, extent, kCaptureSlots, [&](uint64_t k) { return output.path(uint32_t(k), n, options.model); }, {},
                 static_cast<VkSampleCountFlagBits>(options.samples));
    FrameLoop loop(ctx, sink);
    Progress progress(options);

    FrameSequence sequence;
    sequence.frames = n;
    sequence.camera = [&](uint32_t k) { return turntable(camera, options.turn_degrees * std::numbers::pi / 180.0 * k / n); };
    sequence.cancelled = options.cancelled;
    if (options.progress) sequence.hook = &progress;
    const SequenceResult run = loop.run(renderer, sequence);
    if (run.cancelled) return {run.delivered, 0.0, true};  // the sink still writes what it queued

    sink.drain();
    if (options.progress) options.progress(n, n);
    const auto end = std::chrono::steady_clock::now();
    return {n, std::chrono::duration<double>(end - start).count(), false};
}

}  // namespace lambert
