#include "bench/perf_encode.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <sys/resource.h>

#include "bench/frame_timer.hpp"
#include "image/image_write.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "scene/scene_source.hpp"

namespace lambert::bench {
namespace {

using Clock = std::chrono::steady_clock;

// CPU time of this process (every thread), ms: encoding without the wait for the disk.
double cpu_ms() {
    rusage u{};
    ::getrusage(RUSAGE_SELF, &u);
    return (double(u.ru_utime.tv_sec) + double(u.ru_stime.tv_sec)) * 1e3 +
           (double(u.ru_utime.tv_usec) + double(u.ru_stime.tv_usec)) * 1e-3;
}

struct Case {
    const char* name;
    OutputSpec spec;
    const char* file;
};

}  // namespace

void run_encode_rows(const vk::Context& ctx, const PerfOptions& o, PerfResult& result, std::FILE* log) {
    SceneFileOptions so;
    so.aspect = o.size.aspect();
    const Scene scene = load_scene("default", so);
    const std::filesystem::path dir = o.out / "encode";
    std::filesystem::create_directories(dir);

    HeadlessFrames eight(ctx, o.size);
    HeadlessFrames floats(ctx, o.size, VK_SAMPLE_COUNT_1_BIT, ColorPrecision::Float32);
    Renderer r8(ctx, eight.target().format()), rf(ctx, floats.target().format());
    r8.set_scene(scene);
    rf.set_scene(scene);
    const RgbaImage image8 = RgbaImage::copy_of(eight.render(r8, scene.camera));
    const RgbaImageF imagef = RgbaImageF::copy_of(floats.render_float(rf, scene.camera));
    FramePixels p8, pf;
    p8.rgba8 = image8.view();
    pf.rgbaf = imagef.view();

    const std::vector<Case> cases = {
        {"PNG 8-bit RGB", {ImageFormat::png8, false, false}, "png8.png"},
        {"PNG 16-bit RGB", {ImageFormat::png16, false, false}, "png16.png"},
        {"OpenEXR half RGB", {ImageFormat::exr_half, false, false}, "half.exr"},
        {"OpenEXR float RGB", {ImageFormat::exr_float, false, false}, "float.exr"},
    };
    const int rounds = o.quick ? 1 : std::max(3, o.term_rounds);
    std::vector<std::vector<double>> ms(cases.size()), cpu(cases.size());
    for (int round = 0; round < rounds; ++round)
        for (std::size_t c = 0; c < cases.size(); ++c) {
            const auto t = Clock::now();
            const double c0 = cpu_ms();
            write_image(dir / cases[c].file, cases[c].spec.needs_float() ? pf : p8, cases[c].spec);
            ms[c].push_back(std::chrono::duration<double, std::milli>(Clock::now() - t).count());
            cpu[c].push_back(cpu_ms() - c0);
        }
    const std::string size = std::to_string(o.size.width) + "x" + std::to_string(o.size.height);
    const double base = median(ms[0]);
    for (std::size_t c = 0; c < cases.size(); ++c) {
        std::vector<double> ratios;
        for (int r = 0; r < rounds; ++r) ratios.push_back(ms[c][r] / ms[0][r]);
        const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
        const auto [mlo, mhi] = std::minmax_element(ms[c].begin(), ms[c].end());
        const auto bytes = std::filesystem::file_size(dir / cases[c].file);
        const double cpu_median = median(cpu[c]);
        char note[256];
        std::snprintf(note, sizeof note, "%d rounds; wall %.1f-%.1f ms; ratio %.2f-%.2f; CPU %.1f ms; %.2f MB file", rounds,
                      *mlo, *mhi, *lo, *hi, cpu_median, double(bytes) / 1e6);
        result.rows.push_back({"encode", "default scene " + size + ": " + cases[c].name, median(ms[c]),
                               c == 0 ? "" : "PNG 8-bit RGB", c == 0 ? NAN : base, c == 0 ? NAN : median(ratios), "ms",
                               note});
        std::fprintf(log, "encode %s: %.2f ms (%.2f-%.2f) vs PNG 8-bit %.2f ms: ratio %.2f (%.2f-%.2f); CPU %.1f ms; %.2f MB\n",
                     cases[c].name, median(ms[c]), *mlo, *mhi, base, median(ratios), *lo, *hi, cpu_median,
                     double(bytes) / 1e6);
    }
}

}  // namespace lambert::bench
