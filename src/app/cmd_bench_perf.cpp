#include "app/cmd_bench_perf.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>

#include <CLI/CLI.hpp>

#include "app/data_dirs.hpp"
#include "app/exit_codes.hpp"
#include "app/size_option.hpp"
#include "bench/perf_run.hpp"

namespace lambert {
namespace {

using bench::PerfOptions;
using bench::PerfResult;

struct PerfArgs {
    std::string size;  // empty: 1920x1080 (--quick: 64x36)
    int frames = 15;
    int runs = 5;
    bool quick = false;
    bool no_culling = false;
    bool terms_only = false;
    bool msaa_only = false;
    bool encode_only = false;
    bool batch_only = false;
    bool sizes_only = false;
    bool capture_only = false;
    bool bunny_only = false;
    bool prep_only = false;
    bool prep_big = false;
    std::string model;  // empty: the 1M-triangle glb (--quick: Box.glb) of the assets folder
    std::string out = "bench-results";
    bool validation = false;
    std::string device;
};

int run_perf(const PerfArgs& a) {
    PerfOptions o;
    o.quick = a.quick;
    const std::string size = !a.size.empty() ? a.size : a.quick ? "64x36" : "1920x1080";
    const auto extent = parse_size(size);
    if (!extent) {
        std::fprintf(stderr, "lambert: --size: '%s' is not WIDTHxHEIGHT with both at least 1\n", size.c_str());
        return kExitUsage;
    }
    if (a.frames < 1 || a.runs < 1) {
        std::fprintf(stderr, "lambert: --frames and --runs must be at least 1\n");
        return kExitUsage;
    }
    o.size = *extent;
    o.frames = a.quick ? 3 : a.frames;
    o.warmup = a.quick ? 1 : 3;
    o.runs = a.quick ? 1 : a.runs;
    o.capture_frames = a.quick ? 3 : 24;
    o.culling = !a.no_culling;
    o.terms_only = a.terms_only;
    o.msaa_only = a.msaa_only;
    o.encode_only = a.encode_only;
    o.batch_only = a.batch_only;
    o.sizes_only = a.sizes_only;
    o.capture_only = a.capture_only;
    o.bunny_only = a.bunny_only;
    o.prep_only = a.prep_only;
    if (a.prep_big) o.prep_max_triangles = 9000000;
    o.validation = a.validation;
    o.device = a.device;
    o.lambert = running_executable();
    // Box.glb and the default model come from the installed (or, for a build-tree binary, the
    // source tree's) assets folder, whatever the working folder (app/data_dirs.hpp). Rows whose
    // model is missing are skipped, each with its reason in the output and in perf.md.
    const DataLookup assets = find_data_dir("assets");
    if (assets.found) o.box = *assets.found / "models/box/Box.glb";
    else o.missing_data = "lambert's assets folder was not found (" + assets.tried_text() + ")";
    if (!a.model.empty()) o.model = a.model;
    else if (assets.found)
        o.model = *assets.found / (a.quick ? "models/box/Box.glb"
                                           : "models/metal-rough-spheres-notex/MetalRoughSpheresNoTextures.glb");
    o.out = a.out;
    std::error_code ec;
    std::filesystem::create_directories(o.out, ec);
    if (ec || !std::filesystem::is_directory(o.out)) {
        std::fprintf(stderr, "lambert: --out: cannot create the folder %s\n", o.out.c_str());
        return kExitOutput;
    }
    PerfResult result;
    uint32_t messages = 0;
    try {
        messages = bench::run_perf_bench(o, result, stdout);
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "lambert: bench perf: %s\n", e.what());
        return kExitUsage;
    }
    std::printf("wrote %s, %s\n", (o.out / "perf.csv").c_str(), (o.out / "perf.md").c_str());
    if (messages != 0) {
        std::fprintf(stderr, "lambert: %u validation message(s)\n", messages);
        return kExitVulkan;
    }
    return kExitOk;
}

}  // namespace

Action add_bench_perf_command(CLI::App& bench, CLI::App** command) {
    auto a = std::make_shared<PerfArgs>();
    CLI::App* cmd = bench.add_subcommand(
        "perf", "Speed against floors and peers: frame vs clear+readback, glmark2, f3d, capture throughput, load; "
                "writes perf.csv and perf.md");
    cmd->add_option("--size", a->size, "Image size WIDTHxHEIGHT (default 1920x1080; --quick: 64x36)");
    cmd->add_option("--frames", a->frames, "Timed frames per case (median reported)")->capture_default_str();
    cmd->add_option("--runs", a->runs, "Whole-process runs per one-shot comparison")->capture_default_str();
    cmd->add_flag("--quick", a->quick, "A tiny run for tests: small size, few frames, no peers, Box.glb");
    cmd->add_option("--model", a->model, "glTF/glb for the one-shot, load and memory rows (default: the 1M-triangle "
                                         "models/metal-rough-spheres-notex glb of lambert's assets folder, "
                                         "share/lambert/assets when installed)");
    cmd->add_flag("--terms-only", a->terms_only,
                  "Only the rows of the cost of each lighting term (sphere scene, paired against the lecture's model)");
    cmd->add_flag("--msaa-only", a->msaa_only,
                  "Only the rows of the cost of 4x and 8x MSAA (paired against one sample per pixel)")
        ->excludes("--terms-only");
    cmd->add_flag("--encode-only", a->encode_only,
                  "Only the rows of the cost of writing each output format (paired against 8-bit PNG)")
        ->excludes("--terms-only")
        ->excludes("--msaa-only");
    cmd->add_flag("--batch-only", a->batch_only,
                  "Only the rows of what a batch of inputs saves against a process per input")
        ->excludes("--terms-only")
        ->excludes("--msaa-only")
        ->excludes("--encode-only");
    cmd->add_flag("--sizes-only", a->sizes_only,
                  "Only the rows of frame, readback and encode time by image size (320x180 ... 7680x4320), beside the "
                  "clear + copy + memcpy floor")
        ->excludes("--terms-only")
        ->excludes("--msaa-only")
        ->excludes("--encode-only")
        ->excludes("--batch-only");
    cmd->add_flag("--prep-only", a->prep_only,
                  "Only the rows of how preparing a mesh grows with its size (parse, load, upload, first frame, "
                  "peak memory; spheres, OBJ and glb files of 1k triangles and up)")
        ->excludes("--terms-only")
        ->excludes("--msaa-only")
        ->excludes("--encode-only")
        ->excludes("--batch-only");
    cmd->add_flag("--capture-only", a->capture_only,
                  "Only the rows of render --frames N against render-only, encode-only and the CPU bound, with their goals")
        ->excludes("--terms-only")
        ->excludes("--msaa-only")
        ->excludes("--encode-only")
        ->excludes("--batch-only")
        ->excludes("--sizes-only");
    cmd->add_flag("--bunny-only", a->bunny_only,
                  "Only the rows of glmark2's bunny: the frame, the render area restricted against the whole image, "
                  "glmark2's phong bunny, and the goal")
        ->excludes("--terms-only")
        ->excludes("--msaa-only")
        ->excludes("--encode-only")
        ->excludes("--batch-only")
        ->excludes("--sizes-only")
        ->excludes("--prep-only")
        ->excludes("--capture-only");
    cmd->add_flag("--prep-big", a->prep_big,
                  "Take the prep rows up to the 8.4M-triangle sphere (default: up to 1M triangles; about a minute more)");
    cmd->add_flag("--no-culling", a->no_culling, "Turn frustum culling off in every case (for before/after rows)");
    cmd->add_option("--out", a->out, "Output folder for perf.csv and perf.md")->capture_default_str();
    cmd->add_flag("--validation", a->validation, "Enable the Khronos validation layer; any message fails the run");
    cmd->add_option("--device", a->device, "Use the first device whose name contains this text");
    *command = cmd;
    return [a] { return run_perf(*a); };
}

}  // namespace lambert
