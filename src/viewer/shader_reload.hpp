// Run-time shader reload for the viewer: recompile the GLSL of the renderer's current variant
// with the glslang library, validate it, and swap the pipeline only when everything succeeded.
#pragma once

#include <filesystem>

namespace lambert {

class Renderer;

// Compiles the current variant's vertex and fragment sources from `shader_dir`. On success the
// renderer uses the new SPIR-V and true is returned; on any error each diagnostic is printed to
// stderr as file:line: message and the last good pipeline keeps running. The GPU must be idle.
bool reload_shaders(Renderer& renderer, const std::filesystem::path& shader_dir);

}  // namespace lambert
