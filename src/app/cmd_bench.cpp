// `lambert bench <benchmark>`: a parent command whose subcommands are benchmarks: `perf`
// (src/app/cmd_bench_perf.cpp, registered below) and
//   lambert bench accuracy [--size WxH]... [--frames N] [--quick] [--out DIR] [--images DIR] [--validation] [--device TEXT]
// which renders the bench scenes in many configurations, times them and compares each frame with
// an analytic reference (src/bench/), writing accuracy.csv, accuracy.md and accuracy.png to DIR;
// with --plot-from CSV it only redraws the plot of an earlier run's CSV into DIR.
// A new benchmark adds its subcommand in add_bench_command and a branch in its action.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/size_option.hpp"
#include "app/data_dirs.hpp"
#include "bench/accuracy_csv.hpp"
#include "bench/accuracy_lod.hpp"
#include "bench/accuracy_plot.hpp"
#include "bench/accuracy_report.hpp"
#include "bench/accuracy_run.hpp"
#include "bench/perf_scenes.hpp"
#include "scene/scene_source.hpp"
#include "app/cmd_bench_perf.hpp"
#include "render/frame_images.hpp"
#include "vk/context.hpp"

namespace lambert {
namespace {

struct AccuracyArgs {
    std::vector<std::string> sizes;  // empty: 1920x1080 and 320x180 (--quick: 160x90)
    int frames = 10;
    bool frames_given = false;
    bool quick = false;
    std::string out = "bench-results";
    bool validation = false;
    std::string device;
    std::string images;  // empty: no PNGs
    std::string plot_from;  // a CSV of an earlier run: redraw its plot only
    bool lod_only = false;  // only the level-of-detail rows (lod.csv, lod.png, accuracy.md with their table)
};

// The models of the level-of-detail rows, loaded for `size`: glmark2's bunny.obj and the
// 1M-triangle glb of the assets folder (--quick: a 20k-triangle sphere); `skipped` says why one
// is missing.
std::vector<bench::LodModel> lod_models(bool quick, Extent size, std::vector<std::string>& skipped) {
    std::vector<bench::LodModel> models;
    if (quick) {
        models.push_back({"sphere 20k", bench::sphere_scene(20000)});
        return models;
    }
    SceneFileOptions so;
    so.aspect = size.aspect();
    const std::filesystem::path bunny = "/usr/share/glmark2/models/bunny.obj";
    if (std::filesystem::exists(bunny)) models.push_back({"bunny.obj", load_scene(bunny.string(), so)});
    else skipped.push_back("bunny.obj: " + bunny.string() + " not found (Debian package glmark2-data)");
    const DataLookup assets = find_data_dir("assets");
    const std::string glb = "models/metal-rough-spheres-notex/MetalRoughSpheresNoTextures.glb";
    if (assets.found && std::filesystem::exists(*assets.found / glb))
        models.push_back({"MetalRoughSpheresNoTextures.glb", load_scene((*assets.found / glb).string(), so)});
    else skipped.push_back("the 1M-triangle glb: lambert's assets folder was not found (" + assets.tried_text() + ")");
    return models;
}

// The folder of an output option, created when missing; false (after the message) when it
// cannot be.
bool make_folder(const char* flag, const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir)) {
        std::fprintf(stderr, "lambert: %s: cannot create the folder %s: %s\n", flag, dir.c_str(),
                     ec ? ec.message().c_str() : "not a folder");
        return false;
    }
    return true;
}

// --plot-from: the plot of an earlier run, without a device.
int replot(const AccuracyArgs& args) {
    bench::BenchResult result;
    try {
        result = bench::read_csv(args.plot_from);
    } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "lambert: --plot-from: %s\n", e.what());
        return kExitInput;
    }
    if (!make_folder("--out", args.out)) return kExitOutput;
    try {
        const bench::PlotOutcome plot = bench::write_plot(args.out, result);
        std::printf("%s\n", plot.message.c_str());
        return plot.made ? kExitOk : kExitOutput;
    } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "lambert: %s\n", e.what());
        return kExitOutput;
    }
}

int run_accuracy(const AccuracyArgs& args) {
    if (!args.plot_from.empty()) return replot(args);
    bench::BenchOptions options;
    options.quick = args.quick;
    if (args.quick) options.floor_size = {64, 64};
    std::vector<std::string> sizes = args.sizes;
    if (sizes.empty()) sizes = args.quick ? std::vector<std::string>{"160x90"} : std::vector<std::string>{"1920x1080", "320x180"};
    for (const std::string& text : sizes) {
        const auto extent = parse_size(text);
        if (!extent) {
            std::fprintf(stderr, "lambert: --size: '%s' is not WIDTHxHEIGHT with both at least 1\n", text.c_str());
            return kExitUsage;
        }
        options.sizes.push_back(*extent);
    }
    if (args.frames < 1) {
        std::fprintf(stderr, "lambert: --frames: must be at least 1, got %d\n", args.frames);
        return kExitUsage;
    }
    options.frames = args.quick && !args.frames_given ? 2 : args.frames;
    options.warmup = args.quick ? 1 : 2;
    options.image_dir = args.images;

    const std::filesystem::path out(args.out);
    for (const auto& [flag, dir] : {std::pair{"--out", out}, std::pair{"--images", options.image_dir}})
        if (!dir.empty() && !make_folder(flag, dir)) return kExitOutput;

    vk::ContextOptions ctx_options;
    ctx_options.validation = args.validation;
    ctx_options.device_name = args.device;
    vk::Context ctx(ctx_options);
    std::printf("device: %s%s%s\n", ctx.properties().deviceName, ctx.validation_enabled() ? ", validation layer " : "",
                ctx.validation_enabled() ? ctx.validation_layer_version().c_str() : "");
    bench::BenchResult result;
    std::vector<bench::LodRow> lod_rows;
    std::vector<std::string> lod_skipped;
    try {
        for (const Extent& e : options.sizes) check_extent(ctx, e);  // refuse before any work
        if (!args.lod_only) result = bench::run_accuracy_bench(ctx, options, stdout);
        lod_rows = bench::run_lod_rows(ctx, lod_models(args.quick, options.sizes.front(), lod_skipped), options.sizes.front(),
                                       args.quick, options.warmup, options.frames, stdout);
    } catch (const std::invalid_argument& e) {  // a size or sample count the device cannot render
        std::fprintf(stderr, "lambert: bench accuracy: %s\n", e.what());
        return kExitUsage;
    }

    try {
        if (args.lod_only) {
            std::ofstream(out / "accuracy.md") << "# lambert bench accuracy --lod-only\n\ndevice: "
                                               << ctx.properties().deviceName << "\n";
        } else {
            bench::write_csv(out / "accuracy.csv", result);
            const bench::PlotOutcome plot = bench::write_plot(out, result);
            bench::write_markdown(out / "accuracy.md", result, plot.message);
            std::printf("%s\n", plot.message.c_str());
        }
        bench::write_lod_csv(out / "lod.csv", lod_rows);
        const bench::PlotOutcome lod_plot = bench::write_lod_plot(out, lod_rows);
        std::ofstream md(out / "accuracy.md", std::ios::app);
        md << bench::lod_markdown(lod_rows, lod_skipped) << "\n" << lod_plot.message << "\n";
        if (!md) throw std::runtime_error("cannot append to " + (out / "accuracy.md").string());
        std::printf("%s\n", lod_plot.message.c_str());
    } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "lambert: %s\n", e.what());
        return kExitOutput;
    }
    for (const bench::Row& first : result.rows) {
        if (first.config.id() != result.rows.front().config.id()) continue;  // once per scene and size
        const auto best = bench::cheapest_within_1_lsb(result, first.scene, first.size);
        std::printf("cheapest within 1 LSB interior, %s %ux%u: %s\n", first.scene.c_str(), first.size.width,
                    first.size.height, best ? (bench::label(best->config) + ", " + std::to_string(best->frame_ms) + " ms").c_str() : "none");
    }
    std::printf("wrote %s%s, %s\n", args.lod_only ? "" : (out / "accuracy.csv").string().append(", ").c_str(),
                (out / "lod.csv").c_str(), (out / "accuracy.md").c_str());
    if (ctx.message_count() != 0) {
        std::fprintf(stderr, "lambert: %u validation message(s)\n", ctx.message_count());
        return kExitVulkan;
    }
    return kExitOk;
}

}  // namespace

Action add_bench_command(CLI::App& app) {
    CLI::App* bench = app.add_subcommand("bench", "Benchmarks: accuracy and perf (see docs/performance.md and docs/accuracy-guide.md)");
    bench->require_subcommand(1);

    auto acc = std::make_shared<AccuracyArgs>();
    CLI::App* cmd = bench->add_subcommand(
        "accuracy", "Error against run time: render fixed scenes in many configurations and compare each with an "
                    "analytic double-precision ray cast; writes a CSV, a markdown report and a plot");
    cmd->add_option("--size", acc->sizes, "Image size WIDTHxHEIGHT; repeat or give a comma-separated list (default "
                                          "1920x1080,320x180; --quick: 160x90)")
        ->delimiter(',');
    CLI::Option* frames = cmd->add_option("--frames", acc->frames, "Timed frames per configuration (median reported)")
                              ->capture_default_str();
    cmd->add_flag("--quick", acc->quick, "A tiny run for tests: few configurations, a small size, 2 frames");
    cmd->add_option("--out", acc->out, "Output folder for accuracy.csv, accuracy.md, accuracy.png")->capture_default_str();
    cmd->add_flag("--validation", acc->validation, "Enable the Khronos validation layer; any message fails the run");
    cmd->add_option("--device", acc->device, "Use the first device whose name contains this text");
    cmd->add_flag("--lod-only", acc->lod_only,
                  "Only the level-of-detail rows (--lod-error at several bounds against the full mesh): lod.csv, lod.png "
                  "and their table in accuracy.md");
    cmd->add_option("--images", acc->images, "Also write each reference and each rendered frame as a PNG to this folder");
    cmd->add_option("--plot-from", acc->plot_from,
                    "Only redraw accuracy.png (and its data and script) into --out from the accuracy.csv of an "
                    "earlier run; renders nothing");

    // `bench perf` (src/app/cmd_bench_perf.cpp; the benchmark is src/bench/perf_*).
    CLI::App* perf_cmd = nullptr;
    const Action perf = add_bench_perf_command(*bench, &perf_cmd);

    return [bench, cmd, acc, frames, perf_cmd, perf] {
        if (bench->got_subcommand(cmd)) {
            acc->frames_given = frames->count() > 0;
            return run_accuracy(*acc);
        }
        if (bench->got_subcommand(perf_cmd)) return perf();
        return int(kExitUsage);
    };
}

}  // namespace lambert
