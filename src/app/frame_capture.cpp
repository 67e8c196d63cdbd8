#include "app/frame_capture.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numbers>
#include <string>

#include "app/interrupt.hpp"
#include "image/png_queue.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"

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

void draw_progress(uint32_t done, uint32_t total) {
    constexpr int kWidth = 40;
    const int filled = int(double(done) / total * kWidth);
    std::fprintf(stderr, "\r[%.*s%*s] %u/%u frames", filled, "########################################", kWidth - filled,
                 "", done, total);
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
}

}  // namespace

CaptureStats capture_frames(const vk::Context& ctx, Renderer& renderer, const Camera& camera, Extent extent,
                            const std::filesystem::path& pattern, const CaptureOptions& options) {
    constexpr uint32_t kSlots = kCaptureSlots;
    const auto start = std::chrono::steady_clock::now();
    OffscreenTarget target(ctx, extent, kSlots);
    const uint32_t n = options.frames;
    auto camera_of = [&](uint32_t k) {
        return turntable(camera, options.turn_degrees * std::numbers::pi / 180.0 * k / n);
    };

    // Two frames are submitted ahead of the one being waited for, so the device starts frame
    // k + 1 the moment frame k is done, without a round trip through this thread. The encoder
    // reads a slot's mapped pixels directly (no copy), so a slot is submitted again only after
    // the encoder finished the frame it held: frame k + 2 reuses the slot of frame k - 1
    // (kCaptureSlots = 3), which the encoder had a whole frame's rendering time to write.
    constexpr uint32_t kAhead = kSlots - 1;
    PngQueue encoder(kSlots - 1);
    for (uint32_t j = 0; j < std::min(kAhead, n); ++j) target.submit(j % kSlots, renderer, camera_of(j));
    for (uint32_t k = 0; k < n; ++k) {
        throw_if_interrupted();  // Ctrl-C stops between frames; frames written so far are whole
        const ImageView8 pixels = target.wait(k % kSlots);
        if (const uint32_t next = k + kAhead; next < n) {
            // Slot next % kSlots holds frame next - kSlots: free once frames 0..next-kSlots are
            // encoded, i.e. next-kSlots+1 jobs completed. (Waiting for one job fewer, as a first
            // version did, let a readback overwrite pixels the encoder could still be reading.)
            if (next >= kSlots) encoder.wait_completed(next - kSlots + 1);
            target.submit(next % kSlots, renderer, camera_of(next));
        }
        encoder.push(pixels, numbered_path(pattern, k, n));
        if (options.progress) draw_progress(k, n);
    }
    encoder.drain();
    if (options.progress) draw_progress(n, n);
    const auto end = std::chrono::steady_clock::now();
    return {n, std::chrono::duration<double>(end - start).count()};
}

}  // namespace lambert
