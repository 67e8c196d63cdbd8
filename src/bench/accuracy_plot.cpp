#include "bench/accuracy_plot.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>


namespace lambert::bench {
namespace {

constexpr double kFloor = 0.01;  // log axes: an RMS of 0 is drawn here

struct Block {
    std::string scene, size, family;  // family empty for a Pareto front
    bool edge = false;                // fronts only: the edge front (else interior)
    int index = 0;                    // gnuplot `index`
};

std::string size_text(Extent e) { return std::to_string(e.width) + "x" + std::to_string(e.height); }

// Text inside a single-quoted gnuplot string.
std::string gp_text(const std::string& s) {
    std::string out;
    for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
    return out;
}

std::string shell_quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

const char* family_colour(const std::string& family) {
    static const std::map<std::string, const char*> colours = {
        {"frag-d-1x", "#1f77b4"}, {"frag-d-4x", "#2ca02c"}, {"vert-d-1x", "#ff7f0e"}, {"vert-d-4x", "#8c564b"},
        {"frag-a-1x", "#d62728"}, {"frag-b-1x", "#9467bd"}, {"frag-c-1x", "#e377c2"}};
    const auto it = colours.find(family);
    return it != colours.end() ? it->second : "#7f7f7f";
}

std::string family_title(const std::string& family) {
    // "frag-d-4x" -> "fragment (d) 4x"
    const std::string shading = family.rfind("vert", 0) == 0 ? "vertex" : "fragment";
    return shading + " (" + family.substr(5, 1) + ") " + family.substr(7);
}

// Short label of a front point: "f256", "v64 4x", "f128 (c)": shading, segments, MSAA beyond
// 1x, the normal method other than (d).
std::string short_label(const Config& c) {
    std::string out = (c.variant == Variant::Gouraud ? "v" : "f") + std::to_string(c.segments);
    if (c.samples != 1) out += " " + std::to_string(c.samples) + "x";
    if (std::string(c.method()) != "d") out += std::string(" (") + c.method() + ")";
    return out;
}

}  // namespace

PlotOutcome write_plot(const std::filesystem::path& dir, const BenchResult& result) {
    // Data: one block per (scene, size, family) sorted by segments, then one per Pareto front.
    std::vector<std::string> scenes, sizes, families;
    auto note = [](std::vector<std::string>& list, const std::string& v) {
        if (std::find(list.begin(), list.end(), v) == list.end()) list.push_back(v);
    };
    for (const Row& r : result.rows) {
        note(scenes, r.scene);
        note(sizes, size_text(r.size));
        note(families, r.config.family());
    }
    std::ostringstream data;
    std::vector<Block> blocks;
    auto begin_block = [&](Block b) {
        if (!blocks.empty()) data << "\n\n";
        b.index = int(blocks.size());
        blocks.push_back(b);
        data << "# " << b.scene << " " << b.size << " " << (b.family.empty() ? (b.edge ? "front-edge" : "front-interior") : b.family) << "\n";
    };
    char line[256];
    for (const std::string& scene : scenes)
        for (const std::string& size : sizes) {
            for (const std::string& family : families) {
                std::vector<const Row*> rows;
                for (const Row& r : result.rows)
                    if (r.scene == scene && size_text(r.size) == size && r.config.family() == family) rows.push_back(&r);
                if (rows.empty()) continue;
                std::sort(rows.begin(), rows.end(), [](const Row* a, const Row* b) { return a->config.segments < b->config.segments; });
                begin_block({scene, size, family});
                for (const Row* r : rows) {
                    std::snprintf(line, sizeof line, "%.5g %.5g %.5g\n", r->frame_ms,
                                  std::max(r->errors.interior_rms, kFloor), std::max(r->errors.edge_rms, kFloor));
                    data << line;
                }
            }
            for (bool edge : {false, true}) {
                std::vector<const Row*> front;
                for (const Row& r : result.rows)
                    if (r.scene == scene && size_text(r.size) == size && (edge ? r.pareto_edge : r.pareto_interior))
                        front.push_back(&r);
                if (front.empty()) continue;
                std::sort(front.begin(), front.end(), [](const Row* a, const Row* b) { return a->frame_ms < b->frame_ms; });
                begin_block({scene, size, "", edge});
                for (const Row* r : front) {
                    std::snprintf(line, sizeof line, "%.5g %.5g \"%s\"\n", r->frame_ms,
                                  std::max(edge ? r->errors.edge_rms : r->errors.interior_rms, kFloor),
                                  short_label(r->config).c_str());
                    data << line;
                }
            }
        }

    // Script: rows = scenes, columns = interior / edge.
    std::ostringstream gp;
    gp << "# Generated by `lambert bench accuracy`; run in this folder: gnuplot accuracy.gp\n"
       << "set terminal pngcairo size 1600," << 520 * scenes.size() + 80 << " font 'DejaVu Sans,10'\n"
       << "set output 'accuracy.png'\n"
       << "set multiplot layout " << scenes.size() << ",2 title 'lambert: error against frame time ("
       << gp_text(result.device) << ", " << result.time_source << "; RMS 0 drawn at " << kFloor
       << ")' margins 0.05,0.80,0.06,0.93 spacing 0.06,0.08\n"
       << "set label 1 'front labels: f / v = per-fragment / per-vertex lighting, then sphere segments, MSAA, "
          "normal method when not (d)' at screen 0.995,0.03 right font ',9'\n"
       << "set logscale xy\nset grid xtics ytics mxtics mytics lc rgb '#dddddd'\n"
       << "set key at screen 0.995,0.93 right top font ',9' box\n"
       << "set xlabel 'median frame time (ms)'\n";
    const char* point_types[] = {"7", "5", "9", "11"};
    bool titled = false;
    for (const std::string& scene : scenes)
        for (bool edge : {false, true}) {
            gp << "set title '" << scene << (edge ? ": edge pixels" : ": interior pixels") << "'\n"
               << "set ylabel '" << (edge ? "edge" : "interior") << " RMS error (8-bit units)'\n";
            const bool with_key = !titled;
            gp << (with_key ? "set key\n" : "unset key\n") << "plot \\\n";
            std::vector<std::string> parts;
            for (const Block& b : blocks) {
                if (b.scene != scene) continue;
                const std::size_t si = std::size_t(std::find(sizes.begin(), sizes.end(), b.size) - sizes.begin());
                const std::string pt = point_types[std::min<std::size_t>(si, 3)];
                std::ostringstream p;
                if (!b.family.empty()) {
                    p << "  'accuracy-plot.dat' index " << b.index << " using 1:" << (edge ? 3 : 2)
                      << " with linespoints lw 1.5 lc rgb '" << family_colour(b.family) << "' pt " << pt << " ps 1.2 title '"
                      << family_title(b.family) << ", " << b.size << "'";
                } else {
                    if (b.edge != edge) continue;
                    p << "  'accuracy-plot.dat' index " << b.index
                      << " using 1:2 with linespoints dt 2 lw 1 lc rgb 'black' pt 6 ps 2.2 title 'Pareto front, " << b.size
                      << "', \\\n  'accuracy-plot.dat' index " << b.index
                      << " using 1:2:3 with labels left offset 0.8,0.5 font ',8' notitle";
                }
                parts.push_back(p.str());
            }
            for (std::size_t i = 0; i < parts.size(); ++i) gp << parts[i] << (i + 1 < parts.size() ? ", \\\n" : "\n");
            if (!titled) gp << "unset label 1\n";  // drawn once, with the first panel
            titled = true;
        }
    gp << "unset multiplot\n";

    for (const auto& [name, text] : {std::pair{"accuracy-plot.dat", data.str()}, std::pair{"accuracy.gp", gp.str()}}) {
        std::ofstream out(dir / name, std::ios::binary | std::ios::trunc);
        out << text;
        if (!out.flush()) throw std::runtime_error((dir / name).string() + ": cannot write");
    }

    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
        return {false, "gnuplot not found: plot skipped (install the Debian package gnuplot-nox, then run `gnuplot "
                       "accuracy.gp` in " + dir.string() + ")"};
    std::filesystem::remove(dir / "accuracy.png");
    const std::string cmd = "cd " + shell_quote(dir.string()) + " && gnuplot accuracy.gp";
    if (std::system(cmd.c_str()) != 0 || !std::filesystem::exists(dir / "accuracy.png"))
        return {false, "gnuplot failed: plot skipped (see its messages above; script " + (dir / "accuracy.gp").string() + ")"};
    return {true, "plot: " + (dir / "accuracy.png").string()};
}

}  // namespace lambert::bench
