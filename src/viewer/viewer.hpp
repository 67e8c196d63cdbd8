// The interactive viewer behind `lambert view`: the same Renderer, FrameImages and FrameLoop as
// headless rendering, on another target (viewer/swapchain_presenter.hpp) in a GLFW window.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "math/camera.hpp"
#include "render/variant.hpp"
#include "scene/camera_request.hpp"
#include "scene/limits.hpp"
#include "scene/model_import.hpp"

namespace lambert {

struct ViewerOptions {
    std::string scene = "default";   // as for `lambert render`
    Extent size{1280, 720};
    bool validation = false;
    std::string device;
    std::optional<Variant> variant;
    uint32_t msaa = 1;  // samples per pixel (1, 2, 4, 8); UnsupportedSamples if the device lacks it
    CameraRequest camera;  // the camera options, applied to the scene and to every reload
    ImportOptions import;  // how OBJ normals are made (--flat-normals, --smooth-angle)
    std::filesystem::path shader_dir;  // GLSL sources for reload (R)
    // Scripted runs (tests, screenshots): stop after this many presented frames (0: run until
    // closed), saving the last frame to `screenshot` when set.
    uint32_t frames = 0;
    std::filesystem::path screenshot;
    // Robustness: during the run, this many resize / minimize / restore cycles.
    uint32_t resize_cycles = 0;
    // Scripted reload: act as if the reload key was pressed after this many frames (0: never).
    uint32_t reload_after = 0;
    bool print_frame_times = false;   // the median frame time at exit, on stdout
    SceneLimits limits;               // for the scene and every reload
    // --lod-error PX: each mesh simplified for the scene's first camera (scene/mesh_lod.hpp), at
    // load and at every reload; 0: exact. Orbiting closer than that camera can show more error.
    double lod_error = 0.0;
};

// The device cannot render ViewerOptions::msaa samples (what() names the device and the counts it
// supports): thrown before the window shows a frame; a usage error for the command line.
struct UnsupportedSamples : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct ViewerResult {
    uint32_t validation_messages = 0;  // counted up to the end of the run (any is a failure)
};

// Runs until the window closes or the script ends. Throws like `lambert render` on set-up
// errors; the command line (src/app/cmd_view.cpp) turns the result into an exit code.
ViewerResult run_viewer(const ViewerOptions& options);

// The keys and mouse actions, as the h key prints them (and `lambert view --help`).
const char* viewer_keys_help();

}  // namespace lambert
