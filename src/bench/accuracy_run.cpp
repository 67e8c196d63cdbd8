#include "bench/accuracy_run.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>

#include "bench/accuracy_reference.hpp"
#include "bench/accuracy_scenes.hpp"
#include "bench/frame_timer.hpp"
#include "image/png_io.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "vk/context.hpp"

namespace lambert::bench {
namespace {

std::string driver_info(const vk::Context& ctx) {
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props.pNext = &driver;
    vkGetPhysicalDeviceProperties2(ctx.physical_device(), &props);
    return driver.driverInfo;
}

// The reference's expected values as an RGBA image.
RgbaImage as_image(const ReferenceImage& ref) {
    RgbaImage img{ref.extent.width, ref.extent.height, std::vector<uint8_t>(4 * ref.cls.size(), 255)};
    for (std::size_t i = 0; i < ref.cls.size(); ++i)
        for (std::size_t c = 0; c < 3; ++c) img.pixels[4 * i + c] = ref.rgb[3 * i + c];
    return img;
}

std::string load_average() {
    std::ifstream in("/proc/loadavg");
    std::string one, five, fifteen;
    if (!(in >> one >> five >> fifteen)) return "";
    return one + " " + five + " " + fifteen;
}

VkSampleCountFlagBits sample_bits(uint32_t samples) { return static_cast<VkSampleCountFlagBits>(samples); }

// One configuration of the current scene and size, set up and compared, collecting its times.
struct Pending {
    Config config;
    const Scene* drawn = nullptr;
    HeadlessFrames* frames = nullptr;  // shared by the configurations with the same sample count
    std::unique_ptr<Renderer> renderer;
    PixelErrors errors;
    LinearErrors linear;
    double float_vs_8bit = 0.0;
    std::vector<double> wall_ms, gpu_ms;
};

// The largest |8-bit value - 255 * clamp(float value)| over the RGB channels of the pixels that
// are not edge pixels of the reference, in 8-bit steps: at most 0.5 (plus float rounding) when
// both frames carry the same values, 1 with MSAA (the 8-bit samples are rounded before the
// resolve). Edge pixels are left out: with MSAA, samples of a pixel whose centre is outside the
// triangle carry vertex values extrapolated beyond [0, 1], which the 8-bit target clamps per
// sample before the resolve and the float target keeps.
double largest_difference(const ReferenceImage& reference, const ImageView8& eight, const ImageViewF& linear) {
    double worst = 0.0;
    for (uint32_t y = 0; y < eight.height; ++y)
        for (uint32_t x = 0; x < eight.width; ++x)
            for (int c = 0; c < 3 && reference.cls[reference.index(x, y)] != PixelClass::Edge; ++c) {
                const double f = std::clamp(double(linear.pixel(x, y)[c]), 0.0, 1.0);
                worst = std::max(worst, std::abs(double(eight.pixel(x, y)[c]) - 255.0 * f));
            }
    return worst;
}

// True when `a` is at least as good as `b` in both and better in one.
bool dominates(double time_a, double err_a, double time_b, double err_b) {
    return time_a <= time_b && err_a <= err_b && (time_a < time_b || err_a < err_b);
}

}  // namespace

BenchResult run_accuracy_bench(const vk::Context& ctx, const BenchOptions& options, std::FILE* progress) {
    BenchResult result;
    result.device = ctx.properties().deviceName;
    result.driver = driver_info(ctx);
    result.frames = options.frames;
    result.warmup = options.warmup;
    result.load_before = load_average();
    FrameTimer timer(ctx);
    result.time_source = timer.has_timestamps() ? "Vulkan timestamps" : "fence wall time";
    const float max_aniso = ctx.properties().limits.maxSamplerAnisotropy;
    result.anisotropy = ctx.sampler_anisotropy() ? "offered, maxSamplerAnisotropy " + std::to_string(int(max_aniso))
                                                 : "not offered: no anisotropic rows";
    for (const BenchScene& scene : bench_scenes()) {
        const std::vector<Config> grid =
            scene.plane ? filter_grid(ctx.sampler_anisotropy()) : config_grid(options.quick, scene.normal_methods);
        // What the renderer draws: tessellations by segments, or the textured floor by filter.
        std::map<std::string, Scene> meshes;
        const std::vector<Extent> sizes = scene.plane ? std::vector<Extent>{options.floor_size} : options.sizes;
        for (const Extent& size : sizes) {
            const ReferenceImage reference = make_reference(scene, size);
            const std::string stem = scene.name + "-" + std::to_string(size.width) + "x" + std::to_string(size.height);
            if (!options.image_dir.empty())
                write_png(options.image_dir / ("reference-" + stem + ".png"), as_image(reference).view());

            // Every configuration is set up, warmed up and compared first; then the timed frames
            // go round-robin over all of them, so that load from other processes on a shared
            // machine spreads over every configuration instead of skewing a few.
            std::map<uint32_t, std::unique_ptr<HeadlessFrames>> images;  // by sample count
            std::map<uint32_t, std::unique_ptr<HeadlessFrames>> float_images;  // float colour, by sample count
            std::vector<Pending> pending;
            for (const Config& config : grid) {
                const std::string key = scene.plane ? config.id() : std::to_string(config.segments);
                auto it = meshes.find(key);
                if (it == meshes.end())
                    it = meshes.emplace(key, scene.plane ? textured_scene(scene, config.filter) : tessellate(scene, config.segments))
                             .first;
                std::unique_ptr<HeadlessFrames>& target = images[config.samples];
                if (!target) target = std::make_unique<HeadlessFrames>(ctx, size, sample_bits(config.samples));
                Pending p{config, &it->second, target.get(),
                          std::make_unique<Renderer>(ctx, target->target().format()), {}, {}, {}};
                p.renderer->set_scene(*p.drawn, config.variant);
                for (int i = 0; i < std::max(1, options.warmup); ++i)
                    timer.frame(p.frames->loop(), *p.renderer, p.drawn->camera);
                p.errors = compare(reference, p.frames->pixels());
                if (!options.image_dir.empty())
                    write_png(options.image_dir / (stem + "-" + config.id() + ".png"), p.frames->pixels());
                // The same frame once more into a float colour target (not timed): the error below
                // one 8-bit step, and how far the 8-bit frame is from the float one rounded.
                std::unique_ptr<HeadlessFrames>& float_target = float_images[config.samples];
                if (!float_target)
                    float_target = std::make_unique<HeadlessFrames>(ctx, size, sample_bits(config.samples),
                                                                    ColorPrecision::Float32);
                Renderer float_renderer(ctx, float_target->target().format());
                float_renderer.set_scene(*p.drawn, config.variant);
                const ImageViewF linear = float_target->render_float(float_renderer, p.drawn->camera);
                p.linear = compare_linear(reference, linear);
                p.float_vs_8bit = largest_difference(reference, p.frames->pixels(), linear);
                pending.push_back(std::move(p));
            }
            for (int round = 0; round < options.frames; ++round)
                for (Pending& p : pending) {
                    const FrameTime t = timer.frame(p.frames->loop(), *p.renderer, p.drawn->camera);
                    p.wall_ms.push_back(t.wall_ms);
                    p.gpu_ms.push_back(t.gpu_ms);
                }

            for (const Pending& p : pending) {
                Row row;
                row.scene = scene.name;
                row.size = size;
                row.config = p.config;
                row.triangles = triangle_count(*p.drawn);
                row.wall_ms = median(p.wall_ms);
                const std::vector<double>& times = timer.has_timestamps() ? p.gpu_ms : p.wall_ms;
                row.frame_ms = median(times);
                row.frame_ms_min = *std::min_element(times.begin(), times.end());
                row.frame_ms_max = *std::max_element(times.begin(), times.end());
                row.errors = p.errors;
                row.linear = p.linear;
                row.float_vs_8bit = p.float_vs_8bit;
                if (progress)
                    std::fprintf(progress,
                                 "[%s %ux%u] %-16s %9.2f ms (wall %9.2f)  interior max %3d rms %7.3f  edge max %3d rms "
                                 "%7.3f  linear interior max %.2e rms %.2e\n",
                                 scene.name.c_str(), size.width, size.height, p.config.id().c_str(), row.frame_ms,
                                 row.wall_ms, row.errors.interior_max, row.errors.interior_rms, row.errors.edge_max,
                                 row.errors.edge_rms, row.linear.interior_max, row.linear.interior_rms);
                result.rows.push_back(std::move(row));
            }
        }
    }
    mark_pareto(result.rows);
    result.load_after = load_average();
    return result;
}

void mark_pareto(std::vector<Row>& rows) {
    for (Row& r : rows) {
        r.pareto_interior = r.pareto_edge = true;
        for (const Row& o : rows) {
            if (&o == &r || o.scene != r.scene || o.size.width != r.size.width || o.size.height != r.size.height)
                continue;
            if (dominates(o.frame_ms, o.linear.interior_rms, r.frame_ms, r.linear.interior_rms)) r.pareto_interior = false;
            if (dominates(o.frame_ms, o.errors.edge_rms, r.frame_ms, r.errors.edge_rms)) r.pareto_edge = false;
        }
        if (r.errors.edge_pixels == 0) r.pareto_edge = false;  // no edges (the textured floor): no edge front
    }
}

}  // namespace lambert::bench
