// The output options of `lambert render` (docs/cli.md#output-formats, #background-and-alpha):
//   --format png|exr   the format of `-o -` (files: the extension decides; a named format must agree)
//   --bit-depth N      PNG 8 (default) or 16; OpenEXR 16 (half, default) or 32 (float)
//   --background R,G,B the clear colour, overriding the scene's (each in [0, 1])
//   --transparent      alpha 0 where nothing is drawn (RGBA PNG, EXR with A)
//   --depth-channel    OpenEXR only: a Z channel, the distance along the view axis
//   --normal-channels  OpenEXR only: N.X, N.Y, N.Z, the world-space shading normal
// Parsed here, resolved into an OutputPlan before any file is read, so that a bad combination is
// a usage error (exit 2) that leaves nothing behind.
#pragma once

#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "image/output_format.hpp"

namespace CLI { class App; }

namespace lambert {

struct Scene;

struct OutputOptions {
    std::string format;
    unsigned bit_depth = 0;  // 0: the format's default
    std::string background;  // "R,G,B", empty: the scene's
    bool transparent = false;
    bool depth_channel = false;
    bool srgb = false;
    bool normal_channels = false;
};

void add_output_options(CLI::App& cmd, OutputOptions& options);

struct OutputPlan {
    OutputSpec spec;
    std::optional<glm::dvec3> background;
    bool to_stdout = false;  // -o -

    // The scene as this plan renders it (the background override).
    void apply(Scene& scene) const;
};

// Throws OutputFormatError (a usage error) naming the option and the problem. `output` is the
// -o value (a path or a name template), `frames` the number of frames of the run.
OutputPlan resolve_output(const OutputOptions& options, const std::string& output, uint32_t frames);

// "0.1,0.2,0.3" -> the colour; each part a finite decimal number in [0, 1], nothing else.
std::optional<glm::dvec3> parse_colour(const std::string& text);

}  // namespace lambert
