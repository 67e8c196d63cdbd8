#include "render/capture.hpp"

#include <chrono>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/frame_loop.hpp"
#include "render/png_sink.hpp"
#include "render/renderer.hpp"

namespace lambert {

namespace {

// Reports each frame once the sink has queued it: the progress bar and the per-frame record;
// and counts the frames that covered nothing (read from the renderer's coverage query of the
// frame's slot once its fence has signalled, before the slot takes another frame).
class Progress final : public FrameHook {
public:
    Progress(const CaptureOptions& o, const std::vector<uint32_t>& list, const Renderer& r)
        : options_(o), list_(list), renderer_(r), last_(std::chrono::steady_clock::now()) {}
    void completed(uint64_t i) override {
        const std::optional<uint64_t> covered = renderer_.covered_samples(static_cast<uint32_t>(i % kCaptureSlots));
        if (covered && *covered == 0 && empty_++ == 0) first_empty_ = list_[i];
    }
    void delivered(uint64_t i) override {
        if (options_.progress) options_.progress(static_cast<uint32_t>(i), static_cast<uint32_t>(list_.size()));
        const auto now = std::chrono::steady_clock::now();
        if (options_.frame_done) options_.frame_done(list_[i], std::chrono::duration<double>(now - last_).count());
        last_ = now;
    }
    uint32_t empty() const { return empty_; }
    uint32_t first_empty() const { return first_empty_; }

private:
    const CaptureOptions& options_;
    const std::vector<uint32_t>& list_;
    const Renderer& renderer_;
    std::chrono::steady_clock::time_point last_;
    uint32_t empty_ = 0, first_empty_ = 0;
};

std::vector<uint32_t> every_frame(uint32_t n) {
    std::vector<uint32_t> all(n);
    for (uint32_t k = 0; k < n; ++k) all[k] = k;
    return all;
}

}  // namespace

CaptureStats capture_frames(const vk::Context& ctx, Renderer& renderer, const Camera& camera, Extent extent,
                            const OutputName& output, const CaptureOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const uint32_t n = options.frames;
    const std::vector<uint32_t> list = options.frame_list ? *options.frame_list : every_frame(n);
    for (const uint32_t k : list)
        if (k >= n) throw std::invalid_argument("capture_frames: frame " + std::to_string(k) + " of " + std::to_string(n));
    const auto count = static_cast<uint32_t>(list.size());
    // Frame i of the sequence is absolute frame list[i]: its name and its angle come from that
    // number and n alone, so any task that renders it writes the same bytes.
    PngSink sink(ctx, extent, kCaptureSlots, [&](uint64_t i) { return output.path(list[i], n, options.model); }, {},
                 static_cast<VkSampleCountFlagBits>(options.samples), options.output);
    FrameLoop loop(ctx, sink);
    Progress progress(options, list, renderer);

    FrameSequence sequence;
    sequence.frames = count;
    sequence.camera = [&](uint32_t i) {
        const uint32_t k = list[i];
        return turntable(camera, options.turn_degrees * std::numbers::pi / 180.0 * k / n);
    };
    sequence.cancelled = options.cancelled;
    sequence.hook = &progress;
    const SequenceResult run = loop.run(renderer, sequence);
    if (run.cancelled) return {run.delivered, 0.0, true, progress.empty(), progress.first_empty()};  // the sink still writes what it queued

    sink.drain();
    if (options.progress) options.progress(count, count);
    const auto end = std::chrono::steady_clock::now();
    return {count, std::chrono::duration<double>(end - start).count(), false, progress.empty(), progress.first_empty()};
}

}  // namespace lambert
