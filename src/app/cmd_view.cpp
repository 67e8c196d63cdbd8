// `lambert view [SCENE]`: the interactive viewer (built with LAMBERT_VIEWER=ON).
#include <cstdio>
#include <memory>

#include <CLI/CLI.hpp>

#include "app/camera_options.hpp"
#include "app/commands.hpp"
#include "app/data_dirs.hpp"
#include "app/exit_codes.hpp"
#include "app/limit_options.hpp"
#include "app/lod_option.hpp"
#include "app/msaa_option.hpp"
#include "app/normal_options.hpp"
#include "app/size_option.hpp"
#include "viewer/viewer.hpp"

namespace lambert {
namespace {

struct ViewArgs {
    ViewerOptions options;
    std::string size = "1280x720";
    std::string variant;
    CameraOptions camera;
    NormalOptions normals;
};

int run_view(ViewArgs& args) {
    const auto extent = parse_size(args.size);
    if (!extent) {
        std::fprintf(stderr, "lambert: --size: '%s' is not WIDTHxHEIGHT with both at least 1\n", args.size.c_str());
        return kExitUsage;
    }
    args.options.size = *extent;
    args.options.camera = args.camera.request();
    args.normals.apply(args.options.import);
    if (args.options.shader_dir.empty())
        std::fprintf(stderr, "lambert: view: lambert's shader sources were not found (%s): the reload key reloads the "
                             "scene only; pass --shader-dir DIR\n", find_data_dir("shaders").tried_text().c_str());
    if (!args.variant.empty()) {
        args.options.variant = parse_variant(args.variant);
        if (!args.options.variant) {
            std::fprintf(stderr, "lambert: --variant: '%s' is not ambient, rigid or full\n", args.variant.c_str());
            return kExitUsage;
        }
    }
    ViewerResult result;
    try {
        result = run_viewer(args.options);
    } catch (const UnsupportedSamples& e) {
        std::fprintf(stderr, "lambert: --msaa %u: %s\n", args.options.msaa, e.what());
        return kExitUsage;
    }
    if (result.validation_messages != 0) {
        std::fprintf(stderr, "lambert: %u validation message(s)\n", result.validation_messages);
        return kExitVulkan;
    }
    return kExitOk;
}

}  // namespace

Action add_view_command(CLI::App& app) {
    auto args = std::make_shared<ViewArgs>();
    // Empty when not found (app/data_dirs.hpp): then the reload key reloads the scene only.
    if (const auto dir = find_data_dir("shaders").found) args->options.shader_dir = *dir;
    CLI::App* cmd = app.add_subcommand("view", "Open a window on a scene (orbit, light and reload keys; h prints them)");
    cmd->add_option("scene", args->options.scene, "Scene: as for render")->capture_default_str();
    cmd->add_option("--size", args->size, "Window size WIDTHxHEIGHT")->capture_default_str();
    cmd->add_option("--variant", args->variant, "Force a pipeline variant: ambient, rigid or full");
    cmd->add_option("--shader-dir", args->options.shader_dir, "GLSL sources recompiled by the reload key")
        ->capture_default_str();
    cmd->add_flag("--validation", args->options.validation, "Enable the Khronos validation layer; any message fails the run");
    cmd->add_option("--device", args->options.device, "Use the first device whose name contains this text");
    cmd->add_option("--frames", args->options.frames, "Scripted run: exit after this many frames (0: until closed)");
    cmd->add_option("--screenshot", args->options.screenshot,
                    "PNG for the s key; in a scripted run, the last frame is saved here");
    cmd->add_option("--resize-cycles", args->options.resize_cycles,
                    "Scripted robustness run: this many resize / minimize / restore cycles");
    cmd->add_option("--reload-after", args->options.reload_after,
                    "Scripted run: reload the scene and shaders after this many frames");
    cmd->add_flag("--frame-times", args->options.print_frame_times, "Print the median frame time at exit");
    add_msaa_option(*cmd, args->options.msaa);
    add_lod_option(*cmd, args->options.lod_error);
    args->camera.add_to(*cmd);
    args->normals.add_to(*cmd);
    add_limit_options(*cmd, args->options.limits);
    cmd->footer(std::string("\n") + viewer_keys_help());
    return [args] { return run_view(*args); };
}

}  // namespace lambert
