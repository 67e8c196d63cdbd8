#include "render/capture.hpp"

#include <algorithm>
#include <chrono>
#include <numbers>
#include <string>

#include "render/frame_loop.hpp"
#include "render/png_sink.hpp"

namespace lambert {

std::filesystem::path numbered_path(const std::filesystem::path& pattern, uint32_t frame, uint32_t frames) {
    const std::size_t digits = std::max<std::size_t>(4, std::to_string(frames > 0 ? frames - 1 : 0).size());
    std::string number = std::to_string(frame);
    number.insert(0, digits > number.size() ? digits - number.size() : 0, '0');
    std::filesystem::path p = pattern;
    const std::string ext = p.has_extension() ? p.extension().string() : ".png";
    p.replace_filename(p.stem().string() + "-" + number + ext);
    return p;
}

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
                            const std::filesystem::path& pattern, const CaptureOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const uint32_t n = options.frames;
    PngSink sink(ctx, extent, kCaptureSlots, [&](uint64_t k) { return numbered_path(pattern, uint32_t(k), n); });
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
