#include "bench/perf_sizes.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <sys/resource.h>

#include "bench/frame_timer.hpp"
#include "bench/perf_scenes.hpp"
#include "image/png_io.hpp"
#include "render/frame_images.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "scene/scene_source.hpp"
#include "vk/context.hpp"

namespace lambert::bench {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

std::string size_text(Extent e) { return std::to_string(e.width) + "x" + std::to_string(e.height); }

// CPU time of every thread of this process so far (ours and lavapipe's), ms: on a loaded
// machine steadier than the wall clock, which also counts the time other processes ran.
double cpu_ms() {
    rusage u{};
    ::getrusage(RUSAGE_SELF, &u);
    return (double(u.ru_utime.tv_sec) + double(u.ru_stime.tv_sec)) * 1e3 +
           (double(u.ru_utime.tv_usec) + double(u.ru_stime.tv_usec)) * 1e-3;
}

// ns a pixel of `ms` at `e`.
double ns_px(double ms, Extent e) { return ms * 1e6 / (double(e.width) * double(e.height)); }

struct SizeTimes {
    std::vector<double> frame, with_readback, floor_frame, copy, encode;  // wall
    std::vector<double> frame_cpu, with_cpu, floor_cpu, encode_cpu;       // CPU, every thread
};

}  // namespace

std::vector<Extent> size_row_extents(const PerfOptions& o) {
    if (o.quick) return {o.size, {o.size.width * 2, o.size.height * 2}};
    return {{320, 180}, {640, 360}, {1280, 720}, {1920, 1080}, {3840, 2160}, {7680, 4320}};
}

void run_size_rows(const vk::Context& ctx, const PerfOptions& o, PerfResult& result, std::FILE* log) {
    const std::filesystem::path dir = o.out / "sizes";
    std::filesystem::create_directories(dir);
    std::fprintf(log, "%-10s %10s %16s %18s %16s %24s\n", "size", "pixels", "frame ms (ns/px)", "readback ms (ns/px)",
                 "encode ms (ns/px)", "floor ms (ns/px): clear+copy, memcpy");
    for (const Extent e : size_row_extents(o)) {
        try {
            check_extent(ctx, e);
        } catch (const std::invalid_argument& err) {
            result.skipped.push_back("size " + size_text(e) + ": " + err.what());
            continue;
        }
        SceneFileOptions so;
        so.aspect = e.aspect();
        const Scene scene = load_scene("default", so);
        const Scene clear = clear_scene();
        Renderer renderer(ctx, OffscreenTarget::kFormat), floor_renderer(ctx, OffscreenTarget::kFormat);
        renderer.set_scene(scene);
        renderer.set_frustum_culling(o.culling);
        floor_renderer.set_scene(clear);
        HeadlessFrames frames(ctx, e);
        FrameTimer timer(ctx);
        const std::size_t bytes = std::size_t(e.width) * e.height * 4;
        std::vector<uint8_t> host(bytes);
        // Big images get fewer rounds: the default run stays short, and their medians are steady.
        const double megapixels = double(e.width) * e.height / 1e6;
        const int rounds = o.quick ? 2 : megapixels > 8.0 ? 3 : megapixels > 2.0 ? 5 : std::max(5, o.frames / 2);
        SizeTimes t;
        for (int r = -1; r < rounds; ++r) {  // round -1 warms every case up (first-frame JIT, first touch)
            const bool keep = r >= 0;
            frames.target().set_readback(false);
            double c = cpu_ms();
            const double frame = timer.frame(frames.loop(), renderer, scene.camera).wall_ms;
            const double frame_cpu = cpu_ms() - c;
            frames.target().set_readback(true);
            c = cpu_ms();
            const double with = timer.frame(frames.loop(), renderer, scene.camera).wall_ms;
            const double with_cpu = cpu_ms() - c;
            const auto t0 = Clock::now();
            c = cpu_ms();
            write_png(dir / "frame.png", frames.pixels());
            const double encode = ms_since(t0), encode_cpu = cpu_ms() - c;
            c = cpu_ms();
            const double floor_frame = timer.frame(frames.loop(), floor_renderer, clear.camera).wall_ms;
            const double floor_cpu = cpu_ms() - c;
            const ImageView8 pixels = frames.pixels();
            const auto t1 = Clock::now();
            std::memcpy(host.data(), pixels.data, bytes);
            const double copy = ms_since(t1);
            if (!keep) continue;
            t.frame.push_back(frame);
            t.with_readback.push_back(with);
            t.encode.push_back(encode);
            t.floor_frame.push_back(floor_frame);
            t.copy.push_back(copy);
            t.frame_cpu.push_back(frame_cpu);
            t.with_cpu.push_back(with_cpu);
            t.encode_cpu.push_back(encode_cpu);
            t.floor_cpu.push_back(floor_cpu);
        }
        std::vector<double> readback(t.frame.size());
        for (std::size_t i = 0; i < readback.size(); ++i) readback[i] = std::max(0.0, t.with_readback[i] - t.frame[i]);
        const double frame = median(t.frame), rb = median(readback), encode = median(t.encode);
        const double floor_frame = median(t.floor_frame), copy = median(t.copy), floor = floor_frame + copy;
        std::vector<double> readback_cpu(t.frame_cpu.size());
        for (std::size_t i = 0; i < readback_cpu.size(); ++i) readback_cpu[i] = std::max(0.0, t.with_cpu[i] - t.frame_cpu[i]);
        const double frame_cpu = median(t.frame_cpu), rb_cpu = median(readback_cpu), encode_cpu = median(t.encode_cpu);
        const double floor_cpu = median(t.floor_cpu) + copy;
        const std::string at = size_text(e);
        char note[200];
        std::snprintf(note, sizeof note, "%.2f ns/px; floor %.2f ns/px; CPU %.2f ms (%.2f ns/px), floor CPU %.2f ms; median of %d rounds",
                      ns_px(frame, e), ns_px(floor, e), frame_cpu, ns_px(frame_cpu, e), floor_cpu, rounds);
        result.rows.push_back({"size", at + ": frame (default scene, no readback)", frame,
                               "floor (clear + copy frame, + memcpy)", floor, frame / floor, "ms", note});
        std::snprintf(note, sizeof note, "%.2f ns/px; frame with readback minus frame without; CPU %.2f ms (%.2f ns/px); memcpy %.2f ns/px",
                      ns_px(rb, e), rb_cpu, ns_px(rb_cpu, e), ns_px(copy, e));
        result.rows.push_back({"size", at + ": readback (copy to host memory)", rb, "memcpy of the image", copy,
                               copy > 0.0 ? rb / copy : NAN, "ms", note});
        std::snprintf(note, sizeof note, "%.2f ns/px; CPU %.2f ms (%.2f ns/px); write_png (igzip level 1, Up filter), fsync and rename",
                      ns_px(encode, e), encode_cpu, ns_px(encode_cpu, e));
        result.rows.push_back({"size", at + ": encode (8-bit PNG)", encode, "", NAN, NAN, "ms", note});
        std::snprintf(note, sizeof note, "%.2f ns/px: clear + copy frame %.3f ms (%.2f ns/px), memcpy %.3f ms (%.2f ns/px)",
                      ns_px(floor, e), floor_frame, ns_px(floor_frame, e), copy, ns_px(copy, e));
        result.rows.push_back({"size", at + ": physical floor", floor, "", NAN, NAN, "ms", note});
        std::fprintf(log, "%-10s %10llu %8.2f (%5.2f) %10.2f (%5.2f) %9.2f (%5.2f) %8.2f (%5.2f): %.2f, %.2f\n", at.c_str(),
                     static_cast<unsigned long long>(e.width) * e.height, frame, ns_px(frame, e), rb, ns_px(rb, e), encode,
                     ns_px(encode, e), floor, ns_px(floor, e), floor_frame, copy);
        std::fprintf(log, "%-10s %10s %8.2f (%5.2f) %10.2f (%5.2f) %9.2f (%5.2f) %8.2f (%5.2f)   (CPU ms, every thread)\n", "", "",
                     frame_cpu, ns_px(frame_cpu, e), rb_cpu, ns_px(rb_cpu, e), encode_cpu, ns_px(encode_cpu, e), floor_cpu,
                     ns_px(floor_cpu, e));
    }
}

}  // namespace lambert::bench
