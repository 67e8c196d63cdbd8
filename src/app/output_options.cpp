#include "app/output_options.hpp"

#include <charconv>
#include <cmath>

#include <CLI/CLI.hpp>

#include "scene/scene.hpp"

namespace lambert {

void add_output_options(CLI::App& cmd, OutputOptions& o) {
    cmd.add_option("--format", o.format, "Image format of -o - (standard output): png (default) or exr; a file's extension decides otherwise");
    cmd.add_option("--bit-depth", o.bit_depth,
                   "Bits per channel: PNG 8 (default) or 16; OpenEXR 16 (half, default) or 32 (float)");
    cmd.add_option("--background", o.background, "Background colour R,G,B (each in [0, 1]), overriding the scene's");
    cmd.add_flag("--transparent", o.transparent,
                 "Transparent background: alpha 0 where nothing is drawn, the covered share with --msaa (RGBA PNG, EXR with A)");
    cmd.add_flag("--depth-channel", o.depth_channel,
                 "OpenEXR only: add a float Z channel, each pixel's distance along the view axis (inf where nothing is drawn)");
    cmd.add_flag("--srgb", o.srgb,
                 "8-bit PNG only: write sRGB-encoded values (the colour target is R8G8B8A8_SRGB) instead of linear ones");
    cmd.add_flag("--normal-channels", o.normal_channels,
                 "OpenEXR only: add float N.X, N.Y, N.Z channels, the unit world-space normal the lighting used (0 where "
                 "nothing is drawn)");
}

std::optional<glm::dvec3> parse_colour(const std::string& text) {
    glm::dvec3 c(0.0);
    const char* p = text.data();
    const char* end = text.data() + text.size();
    for (int i = 0; i < 3; ++i) {
        if (i > 0) {
            if (p == end || *p != ',') return std::nullopt;
            ++p;
        }
        double v = 0.0;
        const auto [next, ec] = std::from_chars(p, end, v);
        if (ec != std::errc() || next == p || !std::isfinite(v) || v < 0.0 || v > 1.0) return std::nullopt;
        c[i] = v;
        p = next;
    }
    if (p != end) return std::nullopt;
    return c;
}

OutputPlan resolve_output(const OutputOptions& o, const std::string& output, uint32_t frames) {
    OutputPlan plan;
    plan.to_stdout = output == "-";
    if (plan.to_stdout && frames > 1)
        throw OutputFormatError("-o - writes one image to standard output; --frames " + std::to_string(frames) +
                                " needs a file name template (e.g. -o 'turn-{frame:04}.png')");
    plan.spec = output_spec_for(output, o.format, o.bit_depth, o.transparent, o.depth_channel, o.normal_channels);
    if (o.srgb && plan.spec.format != ImageFormat::png8)
        throw OutputFormatError("--srgb: only 8-bit PNG output is sRGB-encoded; " + describe(plan.spec) +
                                " holds linear values");
    plan.spec.srgb = o.srgb;
    if (!o.background.empty()) {
        plan.background = parse_colour(o.background);
        if (!plan.background)
            throw OutputFormatError("--background: '" + o.background + "' is not R,G,B with each a number in [0, 1]");
        if (o.transparent)
            throw OutputFormatError("--background and --transparent: a transparent background has no colour");
    }
    return plan;
}

void OutputPlan::apply(Scene& scene) const {
    if (background) scene.background = *background;
}

}  // namespace lambert
