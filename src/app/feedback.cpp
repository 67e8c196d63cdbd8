#include "app/feedback.hpp"

#include <cstdio>
#include <memory>

#include "render/empty_frame.hpp"

namespace lambert {
namespace {

void draw_bar(uint32_t done, uint32_t total) {
    constexpr int kWidth = 40;
    const int filled = int(double(done) / total * kWidth);
    std::fprintf(stderr, "\r[%.*s%*s] %u/%u frames", filled, "########################################", kWidth - filled,
                 "", done, total);
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
}

}  // namespace

std::function<void(uint32_t, uint32_t)> capture_progress(bool terminal) {
    if (terminal) return draw_bar;
    auto printed = std::make_shared<uint32_t>(0);  // tenths reported so far
    // (k, N): frame k is queued, so k + 1 frames are; (N, N): all are written, the only 100 %.
    return [printed](uint32_t k, uint32_t total) {
        const uint32_t frames = k == total ? total : k + 1;
        if (k != total && frames == total) return;  // queued, not yet written: the final call says 100 %
        const uint64_t tenths = uint64_t(frames) * 10 / total;
        if (tenths <= *printed) return;
        *printed = static_cast<uint32_t>(tenths);
        std::fprintf(stderr, "lambert: %u%% (%u of %u frames)\n", static_cast<unsigned>(uint64_t(frames) * 100 / total),
                     frames, total);
    };
}

void warn_empty(const Scene& scene, const Camera& camera, Extent extent, const std::string& what) {
    std::fprintf(stderr, "lambert: warning: %s covers no pixel (the image is background only): %s\n", what.c_str(),
                 describe(empty_frame_causes(scene, camera, extent)).c_str());
}

void warn_scene(const Scene& scene) {
    for (const std::string& w : scene.warnings) std::fprintf(stderr, "lambert: warning: %s\n", w.c_str());
}

}  // namespace lambert
