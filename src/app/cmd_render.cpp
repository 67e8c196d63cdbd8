// `lambert render [SCENE...] -o out.png --size WxH`: frames of one or several inputs, headless, to image files.
#include <chrono>
#include <cstdio>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "app/camera_options.hpp"
#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/farm_options.hpp"
#include "app/feedback.hpp"
#include "app/interrupt.hpp"
#include "app/limit_options.hpp"
#include "app/lod_option.hpp"
#include "app/msaa_option.hpp"
#include "app/normal_options.hpp"
#include "app/output_options.hpp"
#include "app/reference_check.hpp"
#include "app/render_batch.hpp"
#include "app/size_option.hpp"
#include "app/stage_timer.hpp"
#include "image/png_io.hpp"
#include "io/standard_output.hpp"
#include "render/capture.hpp"
#include "render/frame_images.hpp"
#include "render/frame_loop.hpp"
#include "render/output_name.hpp"
#include "render/png_sink.hpp"
#include "render/renderer.hpp"
#include "render/shader_features.hpp"
#include "scene/default_light.hpp"
#include "scene/scene_source.hpp"
#include "vk/context.hpp"

namespace lambert {
namespace {

struct RenderArgs {
    std::vector<std::string> scenes;  // empty: "default"; several: a batch on one device (app/render_batch.hpp)
    std::string output = "lambert.png";
    std::string size = "1920x1080";
    std::string variant;  // empty: chosen from the scene
    std::string device;
    bool explain = false;
    bool validation = false;
    NormalOptions normals;
    bool draw_back_faces = false;
    uint32_t frames = 1;
    uint32_t msaa = 1;  // samples per pixel
    CameraOptions camera;
    double turn_degrees = 360.0;
    bool fail_on_empty = false;
    bool timings = false;
    double timeout_seconds = 0.0;  // 0: none
    double lod_error = 0.0;        // --lod-error PX; 0: exact (app/lod_option.hpp)
    SceneLimits limits;
    FarmArgs farm;  // --frame-range, --shard, --skip-existing, --summary (app/farm_options.hpp)
    OutputOptions out;  // app/output_options.hpp
    ReferenceOptions ref;  // --ref, --ref-threshold, --ref-allowed, --diff (app/reference_check.hpp)
    bool output_given = false;  // -o on the command line (with --ref and without it, no file is written)
};

StageTimer g_stages;  // --timings (app/stage_timer.hpp)
TaskSummary g_task;   // --summary, and the frames this task renders (app/farm_options.hpp)

// The frame's fence returned: the --timings row of the first frame, before its PNG is written.
class FirstFrameMark final : public FrameHook {
public:
    void completed(uint64_t) override { g_stages.mark("first frame (incl. readback)"); }
};

// The device and the renderer of a run, made once and shared by every input of a batch (the
// renderer keeps the pipelines it built, render/renderer.hpp). The renderer goes first.
struct Device {
    std::unique_ptr<vk::Context> ctx;
    std::unique_ptr<Renderer> renderer;
};

// Opens the device and makes the renderer. `messages` receives the Context's validation message
// counter, which outlives the Context. Returns kExitUsage for a size or sample count the device
// cannot render.
int open_device(const RenderArgs& args, const OutputPlan& plan, Extent extent, Device& dev,
                std::shared_ptr<const vk::MessageCounter>& messages) {
    vk::ContextOptions options;
    options.validation = args.validation;
    options.device_name = args.device;
    dev.ctx = std::make_unique<vk::Context>(options);
    messages = dev.ctx->message_counter();
    g_task.device = dev.ctx->properties().deviceName;
    g_stages.mark("instance + device");
    try {
        check_extent(*dev.ctx, extent);  // before any pipeline is built
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "lambert: --size: %s\n", e.what());
        return kExitUsage;
    }
    if (const auto refusal = msaa_refusal(*dev.ctx, args.msaa)) {
        std::fprintf(stderr, "lambert: %s\n", refusal->c_str());
        return kExitUsage;
    }
    throw_if_interrupted();
    const TargetFormat format = FrameImages::format_of(
        plan.spec.needs_float() ? ColorPrecision::Float32 : plan.spec.srgb ? ColorPrecision::Srgb8 : ColorPrecision::Unorm8,
        sample_bits(args.msaa), plan.spec.normals);
    dev.renderer = std::make_unique<Renderer>(*dev.ctx, format, args.frames > 1 ? kCaptureSlots : 1);
    dev.renderer->set_transparent(plan.spec.alpha);
    dev.renderer->set_closed_back_culling(!args.draw_back_faces);
    dev.renderer->set_coverage_query(true);  // for the warning when a frame covers nothing (app/feedback.hpp)
    return kExitOk;
}

// The draws of `scene` with the meshes `renderer` holds (Renderer::uploaded_meshes), for the
// empty-frame warning once take_scene emptied the scene's.
Scene uploaded(const Scene& scene, const Renderer& renderer) {
    Scene s;
    s.draws = scene.draws;
    s.meshes = renderer.uploaded_meshes();
    return s;
}

// The frames of one input (`model` its {model} name): pipelines, frames, files, --ref.
int render_input(const RenderArgs& args, Device& dev, const OutputName& output_name, const OutputPlan& plan,
                 const std::vector<uint32_t>& frames, Scene& scene, const std::string& model, Extent extent,
                 std::optional<Variant> forced, const std::vector<LodMesh>& lod) {
    vk::Context& ctx = *dev.ctx;
    Renderer& renderer = *dev.renderer;
    const bool multi = args.frames > 1;
    const TargetFormat format = renderer.format();
    // One frame: its images first, so that their pages are populated (render/frame_images.hpp)
    // while the scene is uploaded and its pipeline built. The PNG is written on this thread once
    // the frame is done, giving up (no file left) once Ctrl-C or SIGTERM arrived; WriteCancelled
    // then becomes Interrupted. --ref without -o compares without writing a file (an empty path:
    // PngSink writes nothing).
    const bool write = args.ref.ref.empty() || args.output_given;
    const std::filesystem::path output = write && !multi ? output_name.path(0, 1, model) : std::filesystem::path();
    std::optional<PngSink> sink;
    if (!multi) {
        sink.emplace(ctx, extent, 1, [&](uint64_t) { return output; }, [] { return interrupted(); }, format.samples,
                     plan.spec);
        g_stages.mark("images");
    }
    // Nothing below reads the meshes but the empty-frame warning, which reads them back from the
    // device: the scene gives them up as they are uploaded (one copy in memory, not two).
    renderer.take_scene(scene, forced);
    g_stages.mark("upload + pipeline");
    g_stages.detail("of which mesh upload", renderer.upload_ms());
    if (args.explain) {
        std::printf("device: %s\n%s\nvariant: %s (%s)\n", ctx.properties().deviceName, cpu_budget_line(g_task).c_str(),
                    info(renderer.variant().variant).name, renderer.variant().reason.c_str());
        if (args.msaa > 1) std::printf("anti-aliasing: %ux MSAA, resolved to one sample per pixel\n", args.msaa);
        std::printf("camera: %s\n", camera_json(scene.camera).c_str());  // a scene file's "camera" (app/camera_options.hpp)
        if (scene.default_light)
            std::printf("light: %s (lambert's default light: the scene has none of its own)\n",
                        light_json(scene.lighting.lights.front()).c_str());
        const ShaderFeatures& f = renderer.features().features;
        const ModulePair modules = shader_modules(f);
        std::printf("shader modules: %s + %s, %u push-constant bytes; pipelines built in this run: %u\n"
                    "terms and inputs (+ kept, - left out):\n",
                    modules.vertex, modules.fragment, push_constant_bytes(f), renderer.pipelines_built());
        for (const std::string& line : renderer.features().explain) std::printf("%s\n", line.c_str());
        print_lod(stdout, args.lod_error, lod);
        uint32_t two_sided = 0;
        for (const Draw& d : scene.draws) two_sided += d.double_sided ? 1u : 0u;
        if (two_sided != 0)
            std::printf("double-sided draws: %u; meshes closed and facing outward among theirs: %u (%s)\n", two_sided,
                        renderer.closed_meshes(),
                        args.draw_back_faces ? "back faces drawn: --draw-back-faces"
                                             : "their back faces are culled wherever the camera is outside them");
    }
    throw_if_interrupted();
    g_task.startup_seconds = task_seconds();
    if (multi) {
        CaptureOptions capture;
        capture.frames = args.frames;
        capture.turn_degrees = args.turn_degrees;
        capture.model = model;
        capture.samples = args.msaa;
        capture.frame_list = frames;
        capture.frame_done = [&](uint32_t k, double seconds) {
            g_task.frames.push_back({k, output_name.path(k, args.frames, capture.model).string(), FrameRecord::Status::written, seconds});
        };
        capture.output = plan.spec;
        capture.progress = capture_progress(::isatty(STDERR_FILENO) != 0);
        capture.cancelled = [] { return interrupted(); };  // Ctrl-C stops between frames; frames written are whole
        const CaptureStats stats = capture_frames(ctx, renderer, scene.camera, extent, output_name, capture);
        if (stats.cancelled) throw_if_interrupted();
        if (args.explain)
            std::printf("frames: %u in %.3f s (%.1f frames/s)\n", stats.written, stats.seconds, stats.written / stats.seconds);
        std::fprintf(stderr, "lambert: wrote %u frames, %s to %s, in %.2f s (%.1f frames/s)%s\n", stats.written,
                     output_name.path(frames.front(), args.frames, model).c_str(),
                     output_name.path(frames.back(), args.frames, model).c_str(), stats.seconds, stats.written / stats.seconds,
                     stats.empty ? (", " + std::to_string(stats.empty) + " of them empty").c_str() : "");
        if (stats.empty != 0) {
            warn_empty(uploaded(scene, renderer), turntable(scene.camera, args.turn_degrees * std::numbers::pi / 180.0 * stats.first_empty / args.frames),
                       extent, (args.scenes.size() > 1 ? model + ": " : "") +
                                   (stats.empty == stats.written ? std::string("every frame")
                                                                 : "frame " + std::to_string(stats.first_empty) + " (the first of " +
                                                                       std::to_string(stats.empty) + ")"));
            if (args.fail_on_empty) return kExitEmpty;
        }
    } else {
        FrameLoop loop(ctx, *sink);
        FirstFrameMark first_frame;
        try {
            loop.render(renderer, scene.camera, &first_frame);
            g_task.frames.push_back({0, output.string(), FrameRecord::Status::written, task_seconds() - g_task.startup_seconds});
        } catch (const WriteCancelled&) {
            throw_if_interrupted();
            throw;
        }
        g_stages.mark("PNG");
        if (renderer.covered_samples(0) == uint64_t{0}) {
            warn_empty(uploaded(scene, renderer), scene.camera, extent, (args.scenes.size() > 1 ? model + ": " : "") + "the frame");
            if (args.fail_on_empty) return kExitEmpty;
        }
        if (!args.ref.ref.empty()) return compare_frame(sink->pixels(0), plan.spec, args.ref, model);
    }
    return kExitOk;
}

int run_render(const RenderArgs& args) {
    const std::vector<std::string> inputs = args.scenes.empty() ? std::vector<std::string>{"default"} : args.scenes;
    const auto extent = parse_size(args.size);
    if (!extent) {
        std::fprintf(stderr, "lambert: --size: '%s' is not WIDTHxHEIGHT with both at least 1\n", args.size.c_str());
        return kExitUsage;
    }
    std::optional<Variant> forced;
    if (!args.variant.empty()) {
        forced = parse_variant(args.variant);
        if (!forced) {
            std::fprintf(stderr, "lambert: --variant: '%s' is not ambient, rigid or full\n", args.variant.c_str());
            return kExitUsage;
        }
    }
    std::optional<OutputName> output_name;
    OutputPlan plan;
    try {
        output_name.emplace(args.output);
        output_name->check_frames(args.frames);
        // --ref without -o writes no file: the render is compared in the reference's format.
        const bool ref_only = !args.ref.ref.empty() && !args.output_given;
        plan = resolve_output(args.out, ref_only ? args.ref.ref : args.output, args.frames);
        check_reference_request(args.ref, args.frames);
        check_batch(inputs, *output_name, args.ref, args.output_given, plan.to_stdout);
    } catch (const OutputNameError& e) {
        std::fprintf(stderr, "lambert: %s\n", e.what());
        return kExitUsage;
    } catch (const OutputFormatError& e) {
        std::fprintf(stderr, "lambert: %s\n", e.what());
        return kExitUsage;
    }
    if (plan.spec.normals && forced && !info(*forced).normals) {
        std::fprintf(stderr, "lambert: --normal-channels: --variant %s has no normals to write\n", args.variant.c_str());
        return kExitUsage;
    }
    if (plan.to_stdout && ::isatty(STDOUT_FILENO) != 0) {
        std::fprintf(stderr, "lambert: -o -: standard output is a terminal; redirect it to a file or a pipe\n");
        return kExitUsage;
    }
    if (plan.to_stdout) reserve_standard_output();  // from here on only the image reaches stdout
    SceneFileOptions scene_options;
    scene_options.aspect = extent->aspect();
    args.normals.apply(scene_options.import);
    scene_options.limits = args.limits;
    scene_options.camera = args.camera.request();
    // Each input's frames first (a bad --frame-range or --shard is exit 2 before anything loads).
    std::vector<std::vector<uint32_t>> frames;
    try {
        for (const std::string& input : inputs)
            frames.push_back(plan_task(args.farm, args.frames, *output_name, model_stem(input), g_task));
    } catch (const FarmUsageError& e) {
        std::fprintf(stderr, "lambert: %s\n", e.what());
        return kExitUsage;
    }
    apply_cpu_budget(g_task);  // before any Vulkan instance: lavapipe reads LP_NUM_THREADS then
    install_interrupt_handlers();  // from here on Ctrl-C stops promptly, leaving no partial file (app/interrupt.hpp)
    if (args.timeout_seconds > 0.0) set_deadline(args.timeout_seconds);
    if (args.timings) g_stages.enable();

    // Inputs in order on one device; the first error ends the run with its code (the files of
    // earlier inputs stay); a --ref difference lets the rest run and makes the exit code 8.
    // `messages` is read after `dev` is gone: the layer reports objects still alive at
    // vkDestroyDevice.
    std::shared_ptr<const vk::MessageCounter> messages;
    int code = kExitOk;
    {
        Device dev;
        for (std::size_t i = 0; i < inputs.size(); ++i) {
            Scene scene = load_scene(inputs[i], scene_options);
            warn_scene(scene);
            plan.apply(scene);
            g_stages.mark("parse + load");
            // From the camera the frames start at: with --frames, any turntable angle.
            const std::vector<LodMesh> lod = apply_lod_option(
                scene, args.lod_error, LodView{scene.camera, *extent, args.frames > 1 && args.turn_degrees != 0.0});
            if (!lod.empty()) g_stages.mark("level of detail");
            throw_if_interrupted();
            if (frames[i].empty()) continue;  // every frame of this task exists, or its shard is empty
            if (!dev.ctx)
                if (const int c = open_device(args, plan, *extent, dev, messages); c != kExitOk) return c;
            const int c = render_input(args, dev, *output_name, plan, frames[i], scene, model_stem(inputs[i]), *extent, forced,
                                        lod);
            if (c == kExitDiffers || c == kExitEmpty) {  // the other inputs still run; the first such code stays
                if (code == kExitOk) code = c;
            }
            else if (c != kExitOk) return c;
        }
    }
    if (!messages) return code;  // nothing to render: no device was needed
    g_stages.mark("teardown");
    g_stages.print(stderr);
    if (messages->total() != 0) {
        std::fprintf(stderr, "lambert: %u validation message(s)\n", messages->total());
        return kExitVulkan;
    }
    return code;  // kExitDiffers: --ref found the image different; kExitEmpty: --fail-on-empty
}

}  // namespace

Action add_render_command(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand("render", "Render one or several inputs headless to PNG or OpenEXR files");
    cmd->add_option("scene", args->scenes,
                    "Scenes: 'default' (the default) or 'clear' (built in), scene files (.json) or models (.gltf, .glb, "
                    ".obj); several are rendered in order on one device, named by {model} in -o");
    CLI::Option* output = cmd->add_option("-o,--output", args->output,
                    "Output .png or .exr path, or name template: {frame}, {frame:04}, {model} (written atomically); - for standard output")->capture_default_str();
    cmd->add_option("--size", args->size, "Image size WIDTHxHEIGHT")->capture_default_str();
    cmd->add_option("--variant", args->variant, "Force a pipeline variant: ambient, rigid or full");
    cmd->add_option("--frames", args->frames,
                    "Write N frames of a camera turntable as numbered PNGs (OUT-0000.png, ...)")
        ->check(CLI::Range(1u, 1000000u));
    cmd->add_option("--turn", args->turn_degrees, "Total camera turn over all frames, degrees")
        ->capture_default_str()
        ->check(CLI::Range(-1e6, 1e6));
    args->normals.add_to(*cmd);
    cmd->add_flag("--fail-on-empty", args->fail_on_empty,
                  "Exit 9 when a frame covers no pixel (the image is background only; the PNG is still written)");
    cmd->add_flag("--draw-back-faces", args->draw_back_faces,
                  "Draw the back faces of double-sided closed meshes too (default: culled when the camera is outside "
                  "them, where they cannot be seen)");
    cmd->add_flag("--timings", args->timings, "Print a start-up breakdown (load, device, upload + pipeline, first frame, PNG) to stderr");
    cmd->add_flag("--explain", args->explain, "Print the device and the pipeline variant chosen, and why");
    cmd->add_flag("--validation", args->validation, "Enable the Khronos validation layer; any message fails the run");
    cmd->add_option("--device", args->device, "Use the first device whose name contains this text");
    cmd->add_option("--timeout", args->timeout_seconds,
                    "Give up after this many seconds (exit 124, no partial file); 0: no limit")
        ->check(CLI::Range(0.0, 1e9));
    add_msaa_option(*cmd, args->msaa);
    add_lod_option(*cmd, args->lod_error);
    args->camera.add_to(*cmd);
    add_output_options(*cmd, args->out);
    add_reference_options(*cmd, args->ref);
    add_limit_options(*cmd, args->limits);
    add_farm_options(*cmd, args->farm);
    return [args, output] {
        args->output_given = output->count() > 0;
        return run_task(args->farm, g_task, [args] { return run_render(*args); });
    };
}

}  // namespace lambert
