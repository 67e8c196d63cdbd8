#include "bench/perf_frames.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <thread>
#include <tuple>

#include <sys/resource.h>

#include "bench/accuracy_scenes.hpp"
#include "bench/frame_timer.hpp"
#include "bench/perf_scenes.hpp"
#include "image/png_io.hpp"
#include "render/capture.hpp"
#include "render/frame_images.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "scene/scene_source.hpp"
#include "vk/context.hpp"

namespace lambert::bench {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// CPU time of every thread of this process so far (user + system), in ms.
double process_cpu_ms() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 + double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
}

// Cores this process can get right now on a shared machine: one busy thread per core for
// `ms`, CPU time obtained over wall time.
double available_cores(double ms) {
    const unsigned n = std::max(1u, std::thread::hardware_concurrency());
    const double cpu0 = process_cpu_ms();
    const auto t0 = Clock::now();
    std::vector<std::thread> spinners;
    for (unsigned i = 0; i < n; ++i)
        spinners.emplace_back([ms] {
            const auto start = Clock::now();
            while (ms_since(start) < ms) {
            }
        });
    for (std::thread& t : spinners) t.join();
    return (process_cpu_ms() - cpu0) / ms_since(t0);
}

double vm_hwm_mb() {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
    return std::numeric_limits<double>::quiet_NaN();
}

std::string tris_label(uint64_t n) {
    if (n == 0) return "0 tris";
    if (n >= 1000000) return std::to_string(n / 1000) + "k tris (" + std::to_string(n) + ")";
    return std::to_string((n + 500) / 1000) + "k tris (" + std::to_string(n) + ")";
}

// One scene ready to draw: its renderer, and the frame loop over its headless images (with
// `samples` per pixel, resolved before the readback).
struct Case {
    Case(const vk::Context& ctx, const Scene& s, const PerfOptions& o, VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT)
        : scene(s), renderer(ctx, {OffscreenTarget::kFormat.color, OffscreenTarget::kFormat.depth, samples}),
          frames(ctx, o.size, samples) {
        renderer.set_scene(scene);
        renderer.set_frustum_culling(o.culling);
    }
    Scene scene;
    Renderer renderer;
    HeadlessFrames frames;
    std::vector<double> wall, gpu;
    // One frame: record + submit + wait, including the readback copy unless the target has it
    // off; the GPU time of the same frame from its timestamps.
    void frame(FrameTimer& timer, bool keep) {
        const auto t = Clock::now();
        const FrameTime f = timer.frame(frames.loop(), renderer, scene.camera);
        const double ms = ms_since(t);
        if (!keep) return;
        wall.push_back(ms);
        gpu.push_back(timer.has_timestamps() ? f.gpu_ms : NAN);
    }
};

struct Medians {
    double wall = 0.0, gpu = 0.0;
};

// Alternates frames of `a` and `b` so both see the same machine noise; wall and GPU times come
// from the same frames.
std::pair<Medians, Medians> paired(const vk::Context& ctx, Case& a, Case& b, const PerfOptions& o) {
    FrameTimer timer(ctx);
    a.wall.clear(), a.gpu.clear(), b.wall.clear(), b.gpu.clear();
    for (int i = 0; i < o.warmup + o.frames; ++i) {
        a.frame(timer, i >= o.warmup);
        b.frame(timer, i >= o.warmup);
    }
    return {{median(a.wall), median(a.gpu)}, {median(b.wall), median(b.gpu)}};
}

std::string size_text(Extent e) { return std::to_string(e.width) + "x" + std::to_string(e.height); }

}  // namespace

double ratio_of(double value, double base) {
    return (std::isfinite(base) && base != 0.0) ? value / base : std::numeric_limits<double>::quiet_NaN();
}

void run_load_rows(const PerfOptions& o, PerfResult& result, std::FILE* log) {
    if (o.model.empty()) {
        result.skipped.push_back("load and one-shot rows of the model: no model (" + o.missing_data +
                                 "; pass --model FILE)");
        return;
    }
    if (!std::filesystem::exists(o.model)) {
        result.skipped.push_back("load and one-shot rows of the model: " + o.model.string() + " not found");
        return;
    }
    const double hwm_before = vm_hwm_mb();
    std::vector<double> times;
    uint64_t tris = 0;
    const int runs = o.quick ? 1 : 3;
    for (int i = 0; i < runs; ++i) {
        const auto t = Clock::now();
        const Scene s = load_scene(o.model.string(), SceneFileOptions{});
        times.push_back(ms_since(t));
        tris = triangle_count(s);
    }
    const double hwm_after = vm_hwm_mb();
    const std::string name = o.model.filename().string() + ", " + tris_label(tris) + " drawn";
    result.rows.push_back({"load", name + ": load_scene", median(times), "", NAN, NAN, "ms",
                           "median of " + std::to_string(runs) + ", parse + import, in process"});
    result.rows.push_back({"load", name + ": VmHWM after load", hwm_after, "VmHWM before load", hwm_before,
                           ratio_of(hwm_after, hwm_before), "MB", "/proc/self/status, before any Vulkan object"});
    std::fprintf(log, "load %s: %.1f ms, VmHWM %.1f -> %.1f MB\n", name.c_str(), median(times), hwm_before, hwm_after);
}

void run_frame_rows(const vk::Context& ctx, const PerfOptions& o, PerfResult& result, std::FILE* log) {
    // The floor clears and reads back the whole image: its render area is not restricted.
    Case floor(ctx, clear_scene(), o);
    floor.renderer.set_render_area_restriction(false);
    const std::string at = " at " + size_text(o.size);
    std::vector<uint32_t> counts = o.quick ? std::vector<uint32_t>{10000} : std::vector<uint32_t>{10000, 100000, 1000000};
    if (o.bunny_only) counts.clear();
    double floor_gpu = NAN, floor_wall = NAN;
    if (!o.bunny_only) {
        Case zero(ctx, clear_scene(), o);
        const auto [f, z] = paired(ctx, floor, zero, o);
        floor_gpu = f.gpu;
        floor_wall = f.wall;
        result.rows.push_back({"frame", "0 tris" + at, z.wall, "floor (clear + readback)", f.wall, ratio_of(z.wall, f.wall),
                               "ms", "GPU " + std::to_string(z.gpu) + " ms"});
        std::fprintf(log, "frame 0 tris: %.2f ms, floor %.2f ms (GPU %.2f)\n", z.wall, f.wall, f.gpu);
    }
    for (uint32_t n : counts) {
        Case c(ctx, sphere_scene(n), o);
        const auto [f, m] = paired(ctx, floor, c, o);
        const uint64_t tris = triangle_count(c.scene);
        result.rows.push_back({"frame", "sphere " + tris_label(tris) + at, m.wall, "floor", f.wall,
                               ratio_of(m.wall, f.wall), "ms", "GPU " + std::to_string(m.gpu) + " ms, floor GPU " +
                               std::to_string(f.gpu) + " ms"});
        // Goal: ours <= 1.1 x (floor + the rasterizer's cost of these triangles), the raster cost
        // being the GPU-time difference against the floor.
        const double raster = std::max(0.0, m.gpu - f.gpu);
        result.rows.push_back({"overhead", "sphere " + tris_label(tris) + at, m.wall, "floor + raster cost (GPU delta)",
                               f.wall + raster, ratio_of(m.wall, f.wall + raster), "ms", "goal <= 1.1"});
        std::fprintf(log, "frame sphere %llu tris: %.2f ms (GPU %.2f), floor %.2f ms (GPU %.2f)\n",
                     static_cast<unsigned long long>(tris), m.wall, m.gpu, f.wall, f.gpu);
    }
    (void)floor_gpu;
    (void)floor_wall;

    // The bunny frame, compared with glmark2 by the peer rows (which read the "bunny" row):
    // glmark2's own mesh when it is installed (the 69,666-triangle Stanford bunny, read by our
    // OBJ importer, fit camera: 14.7 % of a 1080p frame covered, glmark2's view 13.9 %), else a
    // sphere of the same triangle count (32 % covered). glmark2 draws into an off-screen
    // framebuffer and reads nothing back, so the compared row has no readback either.
    {
        const std::filesystem::path bunny_obj = "/usr/share/glmark2/models/bunny.obj";
        SceneFileOptions so;
        so.aspect = o.size.aspect();
        const bool have_bunny = !o.quick && std::filesystem::exists(bunny_obj);
        Case c(ctx, have_bunny ? load_scene(bunny_obj.string(), so) : sphere_scene(o.quick ? 5000 : 70000), o);
        const std::string name = (have_bunny ? "glmark2's bunny.obj " : "sphere ") + tris_label(triangle_count(c.scene)) + at;
        const auto [f, with_readback] = paired(ctx, floor, c, o);
        c.frames.target().set_readback(false);
        const auto [f2, m] = paired(ctx, floor, c, o);
        result.rows.push_back({"bunny", name + ", no readback", m.wall, "floor (clear + readback)", f2.wall,
                               ratio_of(m.wall, f2.wall), "ms", "GPU " + std::to_string(m.gpu) + " ms"});
        result.rows.push_back({"frame", name + ", with readback", with_readback.wall, "floor", f.wall,
                               ratio_of(with_readback.wall, f.wall), "ms", "GPU " + std::to_string(with_readback.gpu) + " ms"});
        std::fprintf(log, "bunny frame (%s): %.2f ms without readback, %.2f ms with\n", name.c_str(), m.wall,
                     with_readback.wall);
        // The render area restricted to the rectangle the bunny can cover (the default) against
        // the whole image cleared and rendered, both without readback, over `rounds` pairings.
        Case whole(ctx, c.scene, o);
        whole.renderer.set_render_area_restriction(false);
        whole.frames.target().set_readback(false);
        std::vector<double> ratios;
        Medians on{}, off{};
        for (int round = 0; round < (o.quick ? 1 : 3); ++round) {
            std::tie(on, off) = paired(ctx, c, whole, o);
            ratios.push_back(ratio_of(on.wall, off.wall));
        }
        const PixelRect r = c.renderer.render_area();
        const double share = double(r.x1 - r.x0) * (r.y1 - r.y0) / (double(o.size.width) * o.size.height);
        const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
        result.rows.push_back({"area", name + ", render area restricted", on.wall, "whole image", off.wall,
                               ratio_of(on.wall, off.wall), "ms",
                               "area " + std::to_string(r.x1 - r.x0) + "x" + std::to_string(r.y1 - r.y0) + " (" +
                                   std::to_string(int(std::lround(share * 100))) + " % of the image); per round " +
                                   std::to_string(*lo).substr(0, 4) + " to " + std::to_string(*hi).substr(0, 4) +
                                   "; GPU " + std::to_string(on.gpu) + " vs " + std::to_string(off.gpu) + " ms"});
        std::fprintf(log, "bunny render area: %.2f ms (restricted, %.0f %% of the image) vs %.2f ms (whole), per round %.2f to %.2f\n",
                     on.wall, share * 100, off.wall, *lo, *hi);
    }
    if (o.bunny_only) return;
    // Frustum culling: a grid of spheres, most outside the view.
    {
        const uint32_t side = o.quick ? 3 : 8;
        Case on(ctx, sphere_grid_scene(side, o.quick ? 2000 : 16000), o);
        PerfOptions off_options = o;
        off_options.culling = false;
        Case off(ctx, on.scene, off_options);
        const auto [a, b] = paired(ctx, off, on, o);
        const std::string name = "sphere grid " + std::to_string(side * side) + " draws, " +
                                 tris_label(triangle_count(on.scene)) + at;
        result.rows.push_back({"culling", name + (o.culling ? ", culling on" : ", culling off"), b.wall,
                               "culling off", a.wall, ratio_of(b.wall, a.wall), "ms",
                               std::to_string(on.renderer.culled_draws()) + " draws culled a frame; GPU " +
                                   std::to_string(b.gpu) + " vs " + std::to_string(a.gpu) + " ms"});
        std::fprintf(log, "culling: %.2f ms (on) vs %.2f ms (off), %u culled\n", b.wall, a.wall, on.renderer.culled_draws());
    }
    // A model file's frame (the 1M-triangle glb by default).
    if (!o.model.empty() && std::filesystem::exists(o.model)) {
        SceneFileOptions so;
        so.aspect = o.size.aspect();
        Case c(ctx, load_scene(o.model.string(), so), o);
        const auto [f, m] = paired(ctx, floor, c, o);
        const std::string name = o.model.filename().string() + ", " + tris_label(triangle_count(c.scene)) + at;
        result.rows.push_back({"frame", name, m.wall, "floor", f.wall, ratio_of(m.wall, f.wall), "ms",
                               "GPU " + std::to_string(m.gpu) + " ms"});
        std::fprintf(log, "frame %s: %.2f ms (GPU %.2f)\n", o.model.filename().c_str(), m.wall, m.gpu);
        // Back faces of double-sided closed meshes (Renderer::set_closed_back_culling): on
        // (the default) against drawing both sides as the file asks.
        Case both(ctx, c.scene, o);
        both.renderer.set_closed_back_culling(false);
        const auto [on, off] = paired(ctx, c, both, o);
        result.rows.push_back({"culling", name + ", back faces of closed double-sided meshes culled", on.wall,
                               "both sides drawn", off.wall, ratio_of(on.wall, off.wall), "ms",
                               std::to_string(c.renderer.back_culled_draws()) + " draws culled their back faces; GPU " +
                                   std::to_string(on.gpu) + " vs " + std::to_string(off.gpu) + " ms"});
        std::fprintf(log, "closed-mesh back faces: %.2f ms (culled) vs %.2f ms (drawn), %u draws\n", on.wall, off.wall,
                     c.renderer.back_culled_draws());
    }
}

void run_term_rows(const vk::Context& ctx, const PerfOptions& o, PerfResult& result, std::FILE* log) {
    const std::vector<TermScene> scenes = term_scenes(o.quick ? 2000 : 100000);
    Case base(ctx, scenes.front().scene, o);
    const std::string at = ", sphere " + tris_label(triangle_count(base.scene)) + " at " + size_text(o.size);
    const int rounds = std::max(1, o.quick ? 1 : o.term_rounds);
    for (std::size_t i = 1; i < scenes.size(); ++i) {
        Case c(ctx, scenes[i].scene, o);
        std::vector<double> ratios, gpu_ratios, walls, base_walls;
        for (int r = 0; r < rounds; ++r) {
            const auto [b, m] = paired(ctx, base, c, o);
            ratios.push_back(ratio_of(m.wall, b.wall));
            gpu_ratios.push_back(ratio_of(m.gpu, b.gpu));
            walls.push_back(m.wall);
            base_walls.push_back(b.wall);
        }
        const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
        const double ratio = median(ratios);
        char note[160];
        std::snprintf(note, sizeof note, "ratio range %.3f-%.3f over %d paired rounds; GPU-time ratio %.3f", *lo, *hi,
                      rounds, median(gpu_ratios));
        result.rows.push_back({"term", scenes[i].name + at, median(walls), "lecture (ambient + 1 directional diffuse)",
                               median(base_walls), ratio, "ms", note});
        std::fprintf(log, "term %-9s %.2f ms vs lecture %.2f ms: ratio %.3f (%.3f-%.3f), GPU %.3f\n",
                     scenes[i].name.c_str(), median(walls), median(base_walls), ratio, *lo, *hi, median(gpu_ratios));
    }
}

void run_msaa_rows(const vk::Context& ctx, const PerfOptions& o, PerfResult& result, std::FILE* log) {
    SceneFileOptions so;
    so.aspect = o.size.aspect();
    const std::vector<std::pair<std::string, Scene>> scenes = {
        {"default scene", load_scene("default", so)}, {"sphere", sphere_scene(o.quick ? 2000 : 100000)}};
    const int rounds = std::max(1, o.quick ? 1 : o.term_rounds);
    for (const uint32_t n : {4u, 8u}) {
        const auto samples = static_cast<VkSampleCountFlagBits>(n);
        if ((supported_sample_counts(ctx) & samples) == 0) {
            result.skipped.push_back("msaa " + std::to_string(n) + "x: " + result.device + " does not render " +
                                     std::to_string(n) + " samples per pixel");
            continue;
        }
        for (const auto& [label, scene] : scenes) {
            Case one(ctx, scene, o), many(ctx, scene, o, samples);
            std::vector<double> ratios, walls, base_walls, gpu, base_gpu;
            for (int r = 0; r < rounds; ++r) {
                const auto [b, m] = paired(ctx, one, many, o);
                ratios.push_back(ratio_of(m.wall, b.wall));
                walls.push_back(m.wall);
                base_walls.push_back(b.wall);
                gpu.push_back(m.gpu);
                base_gpu.push_back(b.gpu);
            }
            const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
            const auto [wlo, whi] = std::minmax_element(walls.begin(), walls.end());
            const auto [blo, bhi] = std::minmax_element(base_walls.begin(), base_walls.end());
            const std::string name = std::to_string(n) + "x MSAA, " +
                                     (label == "sphere" ? "sphere " + tris_label(triangle_count(scene)) : label) + " at " +
                                     size_text(o.size);
            char note[200];
            std::snprintf(note, sizeof note,
                          "ratio range %.3f-%.3f over %d paired rounds; %.2f-%.2f ms vs %.2f-%.2f ms; GPU %.2f vs %.2f ms",
                          *lo, *hi, rounds, *wlo, *whi, *blo, *bhi, median(gpu), median(base_gpu));
            result.rows.push_back({"msaa", name, median(walls), "1x (one sample)", median(base_walls), median(ratios), "ms", note});
            std::fprintf(log, "msaa %s: %.2f ms vs 1x %.2f ms: ratio %.3f (%.3f-%.3f)\n", name.c_str(), median(walls),
                         median(base_walls), median(ratios), *lo, *hi);
        }
    }
}

void run_capture_rows(const vk::Context& ctx, const PerfOptions& o, PerfResult& result, std::FILE* log) {
    const uint32_t n = o.capture_frames;
    SceneFileOptions so;
    so.aspect = o.size.aspect();
    const Scene scene = load_scene("default", so);
    const std::filesystem::path dir = o.out / "capture";
    std::filesystem::create_directories(dir);
    const std::string label = "default scene, " + std::to_string(n) + " frames at " + size_text(o.size);

    Renderer renderer(ctx, OffscreenTarget::kFormat, kCaptureSlots);
    renderer.set_scene(scene);
    renderer.set_frustum_culling(o.culling);
    // Render only: the same turntable, every frame rendered and read back, nothing encoded.
    // Encode only: the last frame's pixels, encoded n times on one thread. Then the capture
    // path itself. The three run round-robin, three rounds, medians: the machine's noise then
    // falls on all of them alike.
    HeadlessFrames render_only(ctx, o.size);
    render_only.render(renderer, scene.camera);  // warm-up (first-frame JIT)
    const int rounds = o.quick ? 1 : 3;
    std::vector<double> render_fps_v, render_cpu_v, encode_fps_v, encode_cpu_v, capture_fps_v, capture_cpu_v;
    for (int round = 0; round < rounds; ++round) {
        auto t = Clock::now();
        double cpu = process_cpu_ms();
        for (uint32_t k = 0; k < n; ++k) render_only.render(renderer, turntable(scene.camera, 2.0 * std::numbers::pi * k / n));
        render_fps_v.push_back(n / (ms_since(t) / 1000.0));
        render_cpu_v.push_back((process_cpu_ms() - cpu) / n);  // all threads: ours and lavapipe's
        const RgbaImage image = RgbaImage::copy_of(render_only.pixels());
        t = Clock::now();
        cpu = process_cpu_ms();
        for (uint32_t k = 0; k < n; ++k) write_png(dir / "encode-only.png", image.view());
        encode_fps_v.push_back(n / (ms_since(t) / 1000.0));
        encode_cpu_v.push_back((process_cpu_ms() - cpu) / n);
        cpu = process_cpu_ms();
        CaptureOptions capture;  // the `render --frames N` path itself
        capture.frames = n;
        const double seconds = capture_frames(ctx, renderer, scene.camera, o.size, dir / "frame.png", capture).seconds;
        capture_fps_v.push_back(n / seconds);
        capture_cpu_v.push_back((process_cpu_ms() - cpu) / n);
    }
    const double render_fps = median(render_fps_v), render_cpu = median(render_cpu_v);
    const double encode_fps = median(encode_fps_v), encode_cpu = median(encode_cpu_v);
    const double capture_fps = median(capture_fps_v), capture_cpu = median(capture_cpu_v);
    std::string per_round;  // capture / slower stage of the same round
    for (std::size_t r = 0; r < capture_fps_v.size(); ++r) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%s%.2f", r ? ", " : "", capture_fps_v[r] / std::min(render_fps_v[r], encode_fps_v[r]));
        per_round += buf;
    }
    // Both stages are CPU work: overlapped, they cannot beat (cores this process can get) /
    // (render + encode CPU ms a frame). Other processes on a shared machine take cores away.
    const double cores = available_cores(300.0);
    const double cpu_bound_fps = 1000.0 * cores / (render_cpu + encode_cpu);
    const double slower = std::min(render_fps, encode_fps);
    result.rows.push_back({"capture", label + ": render --frames N", capture_fps,
                           render_fps <= encode_fps ? "render-only (slower)" : "encode-only (slower)", slower,
                           ratio_of(capture_fps, slower), "frames/s", "goal >= 0.9; per round " + per_round});
    result.rows.push_back({"capture", label + ": render --frames N vs CPU bound", capture_fps,
                           "cores available (" + std::to_string(cores) + ") / (render + encode CPU ms a frame)",
                           cpu_bound_fps,
                           ratio_of(capture_fps, cpu_bound_fps), "frames/s",
                           "capture used " + std::to_string(capture_cpu) + " CPU ms a frame"});
    result.rows.push_back({"capture", label + ": render-only", render_fps, "", NAN, NAN, "frames/s",
                           "render + readback; " + std::to_string(render_cpu) + " CPU ms a frame (all threads)"});
    result.rows.push_back({"capture", label + ": encode-only", encode_fps, "", NAN, NAN, "frames/s",
                           "write_png, one thread; " + std::to_string(encode_cpu) + " CPU ms a frame"});
    std::fprintf(log, "capture: %.1f frames/s (%.1f CPU ms a frame); render-only %.1f (%.1f CPU ms), encode-only %.1f (%.1f CPU ms); CPU bound %.1f frames/s on the %.2f cores available; capture / slower stage per round: %s\n",
                 capture_fps, capture_cpu, render_fps, render_cpu, encode_fps, encode_cpu, cpu_bound_fps, cores,
                 per_round.c_str());
}

}  // namespace lambert::bench
