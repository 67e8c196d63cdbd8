#include "bench/accuracy_report.hpp"

#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "bench/accuracy_scenes.hpp"

namespace lambert::bench {
namespace {

std::string format(const char* fmt, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

std::string size_text(Extent e) { return std::to_string(e.width) + "x" + std::to_string(e.height); }

std::ofstream open_for_writing(const std::filesystem::path& path) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path.string() + ": cannot open for writing");
    return out;
}

void finish(std::ofstream& out, const std::filesystem::path& path) {
    out.flush();
    if (!out) throw std::runtime_error(path.string() + ": write failed");
}

std::string today_utc() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    gmtime_r(&now, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d", &tm);
    return buf;
}

bool is_floor(const Row& r) { return r.config.filter != Filter::None; }

// The distinct sizes of the untextured scenes, in order of first appearance.
std::vector<Extent> sizes_of(const BenchResult& r) {
    std::vector<Extent> out;
    for (const Row& row : r.rows) {
        if (is_floor(row)) continue;
        bool seen = false;
        for (const Extent& e : out) seen = seen || (e.width == row.size.width && e.height == row.size.height);
        if (!seen) out.push_back(row.size);
    }
    return out;
}
// The scenes of the result (the textured floor's, or the others), in order of first appearance.
std::vector<std::string> scenes_of(const BenchResult& r, bool floor) {
    std::vector<std::string> out;
    for (const Row& row : r.rows)
        if (is_floor(row) == floor && (out.empty() || out.back() != row.scene)) out.push_back(row.scene);
    return out;
}

// The textured floor's rows: one table, a row per scene and filter.
void write_floor_section(std::ostringstream& md, const BenchResult& result) {
    if (scenes_of(result, true).empty()) return;
    std::string scenes;
    std::optional<TexturedPlane> plane;
    for (const BenchScene& s : bench_scenes())
        if (s.plane) {
            scenes += (scenes.empty() ? "" : ", ") + s.name;
            plane = s.plane;
        }
    const auto codes = [&](int i) {
        const std::array<uint8_t, 3>& c = plane->codes[std::size_t(i)];
        return std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]);
    };
    md << "\n## Texture filtering on the textured floor\n\n"
       << "A " << plane->texels << "x" << plane->texels << " checker of " << plane->square << "x" << plane->square
       << "-texel squares (sRGB codes " << codes(0) << " and " << codes(1)
       << "), repeated over a plane that fills the frame, seen with the view axis at the angle from the normal that "
          "the scene's name gives (" << scenes << "; one texel per pixel across the centre at 256x256). *Reference*: per pixel, the exact average of the "
          "texture over the pixel's footprint on the plane (the box filter of the pixel square, integrated "
          "analytically in double, in linear light), then the same lighting and 8-bit rounding as the renderer. "
          "Nearest and linear without mipmaps alias (one or four texels stand for a footprint of many); mipmaps "
          "remove the aliasing but blur at grazing angles, where the level is chosen by the long axis of the "
          "footprint; anisotropic filtering takes several samples along that axis. No filter is expected within "
          "1 LSB of a box-filtered reference. Anisotropic filtering on this device: "
       << (result.anisotropy.empty() ? "unknown" : result.anisotropy) << ".\n\n"
       << "| scene | size | filter | frame ms | range | interior max | interior mean | interior RMS | >1 | linear interior max "
          "| linear interior RMS | Pareto |\n"
       << "|---|---|---|---:|---|---:|---:|---:|---:|---:|---:|---|\n";
    for (const Row& r : result.rows) {
        if (!is_floor(r)) continue;
        const PixelErrors& e = r.errors;
        md << "| " << r.scene << " | " << size_text(r.size) << " | " << filter_name(r.config.filter) << " | "
           << format("%.3f", r.frame_ms) << " | " << format("%.3f", r.frame_ms_min) << "–" << format("%.3f", r.frame_ms_max)
           << " | " << e.interior_max << " | " << format("%.2f", e.interior_mean) << " | "
           << format("%.2f", e.interior_rms) << " | " << format("%.1f%%", 100.0 * e.share_over_1) << " | "
           << format("%.2e", r.linear.interior_max) << " | " << format("%.2e", r.linear.interior_rms) << " | "
           << (r.pareto_interior ? "I" : "") << " |\n";
    }
}

}  // namespace

std::string label(const Config& c) {
    if (c.filter != Filter::None) return filter_name(c.filter);
    return std::string(c.variant == Variant::Gouraud ? "vertex" : "fragment") + " (" + c.method() + ") " +
           std::to_string(c.segments) + " seg " + std::to_string(c.samples) + "x";
}

std::string csv_header() {
    return "scene,width,height,config,shading,normals,segments,rings,msaa,triangles,frames,frame_ms,wall_ms,"
           "interior_pixels,interior_max,interior_rms,edge_pixels,edge_max,edge_rms,background_max,share_over_1,"
           "pareto_interior,pareto_edge,interior_max_linear,interior_rms_linear,edge_rms_linear,float_vs_8bit,interior_mean,"
           "filter,frame_ms_min,frame_ms_max";
}

void write_csv(const std::filesystem::path& path, const BenchResult& result) {
    std::ofstream out = open_for_writing(path);
    out << csv_header() << '\n';
    for (const Row& r : result.rows) {
        const PixelErrors& e = r.errors;
        out << r.scene << ',' << r.size.width << ',' << r.size.height << ',' << r.config.id() << ','
            << r.config.shading() << ',' << r.config.method() << ',' << r.config.segments << ',' << r.config.rings()
            << ',' << r.config.samples << ',' << r.triangles << ',' << result.frames << ','
            << format("%.4f", r.frame_ms) << ',' << format("%.4f", r.wall_ms) << ',' << e.interior_pixels << ','
            << e.interior_max << ',' << format("%.4f", e.interior_rms) << ',' << e.edge_pixels << ',' << e.edge_max
            << ',' << format("%.4f", e.edge_rms) << ',' << e.background_max << ',' << format("%.5f", e.share_over_1)
            << ',' << int(r.pareto_interior) << ',' << int(r.pareto_edge) << ',' << format("%.4e", r.linear.interior_max)
            << ',' << format("%.4e", r.linear.interior_rms) << ',' << format("%.4e", r.linear.edge_rms) << ','
            << format("%.4f", r.float_vs_8bit) << ',' << format("%.4f", e.interior_mean) << ','
            << (is_floor(r) ? filter_key(r.config.filter) : "none") << ',' << format("%.4f", r.frame_ms_min) << ','
            << format("%.4f", r.frame_ms_max) << '\n';
    }
    finish(out, path);
}

std::optional<Row> cheapest_within_1_lsb(const BenchResult& result, const std::string& scene, Extent size) {
    std::optional<Row> best;
    for (const Row& r : result.rows)
        if (r.scene == scene && r.size.width == size.width && r.size.height == size.height &&
            r.errors.interior_max <= 1 && (!best || r.frame_ms < best->frame_ms))
            best = r;
    return best;
}

void write_markdown(const std::filesystem::path& path, const BenchResult& result, const std::string& plot_note) {
    std::ostringstream md;
    md << "# lambert bench accuracy\n\n"
       << "Run " << today_utc() << " on " << result.device;
    if (!result.driver.empty()) md << ", " << result.driver;
    md << ", " << std::thread::hardware_concurrency() << " hardware threads";
    if (!result.load_before.empty())
        md << "; load average (1, 5, 15 min) " << result.load_before << " before and " << result.load_after << " after";
    md << ".\n\n"
       << "- **Frame time**: median of " << result.frames << " frames after " << result.warmup
       << " warm-up frames, each one submission (clear, draws, copy to a host buffer) waited for; measured with "
       << result.time_source << " (the `wall_ms` CSV column is the fence wall time from submit to the end of the "
       << "wait). The timed frames go round-robin over all configurations of a scene and size, so load from other "
          "processes spreads over all of them.\n"
       << "- **Errors** in 8-bit units against an analytic double-precision ray cast (normal = normalize(M^-T n), "
          "the classic lighting model in double with v from the camera, clamped, rounded last). *Interior*: pixels whose reference centre ray hits a surface "
          "and whose coverage is full; compared with the centre value. *Edge*: partial coverage at 8x8 jittered "
          "supersampling, or a different surface than a neighbour; compared with the box-filtered average. "
          "`>1`: share of interior + edge pixels off by more than 1.\n"
       << "- **Linear errors** (columns *linear*): the same frame rendered once more into an R32G32B32A32_SFLOAT "
          "colour target and read back before any quantization, clamped to [0, 1] and compared with the reference "
          "before rounding, in linear units (one 8-bit step is 1/255 = 3.9e-3; the 8-bit figures cannot show errors "
          "below 1/510 = 2.0e-3). *8-bit vs float*: the largest |8-bit value - 255 x float value| over the interior "
          "and background pixels, at most 0.5 when both targets hold the same values (1 with MSAA, whose 8-bit samples "
          "are rounded before the resolve).\n"
       << "- **Pareto**: `I` on the front of frame time vs linear interior RMS, `E` of frame time vs edge RMS (per "
          "scene and size).\n\n";

    md << "## Cheapest configuration with every interior pixel within 1 LSB\n\n"
       << "Other configurations within 1 LSB that are at most 5% slower are listed too: differences that small "
          "are within the timing noise of a shared machine.\n\n"
       << "| scene | size | configuration | frame ms | triangles | interior max / RMS | edge RMS | also within 5% |\n"
       << "|---|---|---|---:|---:|---|---:|---|\n";
    for (const std::string& scene : scenes_of(result, false))
        for (const Extent& size : sizes_of(result)) {
            const std::optional<Row> best = cheapest_within_1_lsb(result, scene, size);
            md << "| " << scene << " | " << size_text(size) << " | ";
            if (!best) {
                md << "none within 1 LSB | | | | | |\n";
                continue;
            }
            std::string close;
            for (const Row& r : result.rows)
                if (r.scene == scene && r.size.width == size.width && r.size.height == size.height &&
                    r.errors.interior_max <= 1 && r.config.id() != best->config.id() && r.frame_ms <= 1.05 * best->frame_ms)
                    close += (close.empty() ? "" : ", ") + label(r.config) + " (" + format("%.2f", r.frame_ms) + ")";
            md << label(best->config) << " | " << format("%.2f", best->frame_ms) << " | " << best->triangles << " | "
               << best->errors.interior_max << " / " << format("%.3f", best->errors.interior_rms) << " | "
               << format("%.2f", best->errors.edge_rms) << " | " << close << " |\n";
        }

    md << "\n## All configurations\n\n"
       << "| scene | size | shading | normals | segments | MSAA | triangles | frame ms | interior max | interior RMS "
          "| edge max | edge RMS | >1 | linear interior max | linear interior RMS | linear edge RMS | 8-bit vs float "
          "| Pareto |\n"
       << "|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
    for (const Row& r : result.rows) {
        if (is_floor(r)) continue;
        const PixelErrors& e = r.errors;
        md << "| " << r.scene << " | " << size_text(r.size) << " | " << r.config.shading() << " | "
           << method_name(r.config.method()) << " | " << r.config.segments << " | " << r.config.samples << "x | "
           << r.triangles << " | " << format("%.2f", r.frame_ms) << " | " << e.interior_max << " | "
           << format("%.3f", e.interior_rms) << " | " << e.edge_max << " | " << format("%.2f", e.edge_rms) << " | "
           << format("%.1f%%", 100.0 * e.share_over_1) << " | " << format("%.2e", r.linear.interior_max) << " | "
           << format("%.2e", r.linear.interior_rms) << " | " << format("%.2e", r.linear.edge_rms) << " | "
           << format("%.2f", r.float_vs_8bit) << " | " << (r.pareto_interior ? "I" : "")
           << (r.pareto_edge ? "E" : "") << " |\n";
    }
    write_floor_section(md, result);
    md << "\n" << plot_note << "\n";

    std::ofstream out = open_for_writing(path);
    out << md.str();
    finish(out, path);
}

}  // namespace lambert::bench
