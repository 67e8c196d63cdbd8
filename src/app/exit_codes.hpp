// Process exit codes (in brief in README.md, in full in docs/cli.md).
#pragma once

namespace lambert {

enum ExitCode : int {
    kExitOk = 0,
    kExitInternal = 1,   // a bug: an unexpected exception
    kExitUsage = 2,      // bad command line
    kExitInput = 3,      // a scene or model that cannot be used
    kExitOutput = 4,     // the output file cannot be written
    kExitNoDevice = 5,   // no Vulkan driver, no suitable device, missing validation layer
    kExitVulkan = 6,     // a Vulkan call failed while rendering
    kExitShader = 7,     // check-shaders: a shader failed to compile, validate or match the C++ layout
    kExitDiffers = 8,    // render --ref, diff: the image differs from the reference beyond the threshold
    kExitEmpty = 9,      // render --fail-on-empty: a frame covered no pixel (the files are written)
    kExitTimeout = 124,      // render --timeout ran out (as timeout(1)); no partial output
    kExitInterrupted = 130,  // SIGINT (Ctrl-C): stopped at a safe point, no partial output (128 + 2)
    kExitTerminated = 143,   // SIGTERM: likewise (128 + 15); see app/interrupt.hpp
};

}  // namespace lambert
