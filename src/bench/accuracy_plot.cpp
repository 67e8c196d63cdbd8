#include "bench/accuracy_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace lambert::bench {
namespace {

// Log axes: an RMS of 0 is drawn at the floor (8-bit units; linear units).
constexpr double kFloor = 0.01;
constexpr double kLinearFloor = 1e-6;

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

// One curve style per configuration family, the same in every panel (so one key serves all).
struct FamilyStyle {
    const char* family;
    const char* title;
    const char* colour;
    int point;
};
constexpr FamilyStyle kStyles[] = {
    {"frag-d-1x", "per fragment, 1x", "#1f77b4", 7},
    {"frag-d-4x", "per fragment, 4x MSAA", "#2ca02c", 5},
    {"vert-d-1x", "per vertex, 1x", "#ff7f0e", 9},
    {"vert-d-4x", "per vertex, 4x MSAA", "#8c564b", 11},
    {"frag-a-1x", "normals (a) mat3(model)", "#d62728", 13},
    {"frag-b-1x", "normals (b) float inverse, CPU", "#9467bd", 13},
    {"frag-c-1x", "normals (c) inverse in the shader", "#e377c2", 13},
    {"tex-nearest", "floor: nearest", "#d62728", 4},
    {"tex-linear", "floor: linear, no mipmaps", "#ff7f0e", 6},
    {"tex-bilinear", "floor: bilinear, nearest mip", "#bcbd22", 8},
    {"tex-trilinear", "floor: trilinear", "#1f77b4", 10},
    {"tex-aniso2x", "floor: anisotropic 2x", "#17becf", 12},
    {"tex-aniso16x", "floor: anisotropic 16x", "#2ca02c", 14},
};

const FamilyStyle* style_of(const std::string& family) {
    for (const FamilyStyle& s : kStyles)
        if (family == s.family) return &s;
    return nullptr;
}

// Short label of a front point: "f256", "v64 4x", "f128 (c)": shading, segments, MSAA beyond
// 1x, the normal method other than (d); on the textured floor the filter's key.
std::string short_label(const Config& c) {
    if (c.filter != Filter::None) return filter_key(c.filter);
    std::string out = (c.variant == Variant::Gouraud ? "v" : "f") + std::to_string(c.segments);
    if (c.samples != 1) out += " " + std::to_string(c.samples) + "x";
    if (std::string(c.method()) != "d") out += std::string(" (") + c.method() + ")";
    return out;
}

// The two metrics of the panels: interior RMS in linear units from the float target (8-bit units
// for a CSV without it), edge RMS in 8-bit units.
double metric(const Row& r, bool edge, bool linear) {
    if (edge) return std::max(r.errors.edge_rms, kFloor);
    return linear ? std::max(r.linear.interior_rms, kLinearFloor) : std::max(r.errors.interior_rms, kFloor);
}

// A decade-aligned [lo, hi] around every value (log axes with whole decades).
std::pair<double, double> decade_range(const std::vector<double>& values) {
    double lo = 1e300, hi = 0.0;
    for (double v : values) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    if (values.empty()) return {0.1, 1.0};
    return {std::pow(10.0, std::floor(std::log10(lo))), std::pow(10.0, std::ceil(std::log10(hi * 1.0001)))};
}

template <class T>
void note(std::vector<T>& list, const T& v) {
    if (std::find(list.begin(), list.end(), v) == list.end()) list.push_back(v);
}

// One panel: a scene at a size, interior or edge pixels.
struct Panel {
    std::string scene, size;
    bool is_edge = false;
};

}  // namespace

PlotOutcome write_plot(const std::filesystem::path& dir, const BenchResult& result) {
    // The untextured scenes get a row of panels each (interior, then edge, at each size); the
    // textured floor's scenes, which have no edges, an interior panel per scene and size, packed
    // into rows after them.
    std::vector<std::string> scenes, sizes, families, floor_panels;
    std::vector<double> times, interior, edge, floor_times, floor_interior;
    for (const Row& r : result.rows) {
        const bool floor = r.config.filter != Filter::None;
        if (floor) {
            note(floor_panels, r.scene + "\n" + size_text(r.size));
            floor_times.push_back(r.frame_ms);
            floor_interior.push_back(metric(r, false, result.has_linear));
        } else {
            note(scenes, r.scene);
            note(sizes, size_text(r.size));
            times.push_back(r.frame_ms);
            interior.push_back(metric(r, false, result.has_linear));
            edge.push_back(metric(r, true, result.has_linear));
        }
        note(families, r.config.family());
    }
    // The same axes in every panel of a kind: x over all its rows, y over all its rows of the
    // panel's metric. The floor's panels are a kind of their own (a few filters, errors of a few
    // percent), so that their points do not crowd into one corner of the others' decades.
    const std::pair<double, double> x_range[2] = {decade_range(times), decade_range(floor_times)};
    const std::pair<double, double> y_range[3] = {decade_range(interior), decade_range(edge), decade_range(floor_interior)};

    // Data: per panel (scene, size, metric) one block per family sorted by segments, then the
    // Pareto front of that metric sorted by time, with its labels.
    std::ostringstream data, gp;
    int block = 0;
    char line[256];
    auto begin_block = [&](const std::string& what) {
        if (block != 0) data << "\n\n";
        data << "# " << what << "\n";
        return block++;
    };

    std::vector<Panel> panels;
    for (const std::string& scene : scenes)
        for (bool is_edge : {false, true})
            for (const std::string& size : sizes) panels.push_back({scene, size, is_edge});
    for (const std::string& p : floor_panels) panels.push_back({p.substr(0, p.find('\n')), p.substr(p.find('\n') + 1), false});
    const std::size_t columns = 2 * std::max<std::size_t>(1, sizes.size());
    const std::size_t panel_rows = scenes.size() + (floor_panels.size() + columns - 1) / columns;

    gp << "# Generated by `lambert bench accuracy`; run in this folder: gnuplot accuracy.gp\n"
       << "set terminal pngcairo size " << 440 * columns + 40 << "," << 400 * panel_rows + 150
       << " noenhanced font 'DejaVu Sans,10'\n"
       << "set output 'accuracy.png'\n"
       << "set multiplot layout " << panel_rows << "," << columns
       << " margins 0.05,0.98,0.04,0.88 spacing 0.045,0.065\n"
       << "set label 1 'lambert: error against frame time (" << gp_text(result.device) << ", "
       << gp_text(result.time_source) << ")' at screen 0.5,0.985 center font ',14'\n"
       << "set label 2 \"Labels on the Pareto front: f / v = per-fragment / per-vertex lighting, then sphere segments, "
          "MSAA, and the normal method when not (d); on the textured floor, the texture filter. An RMS of 0 is drawn at "
          "the axis floor.\\n"
       << (result.has_linear ? "Interior: a float colour target read back before quantization, in linear units; "
                               "edge: the 8-bit frame, in 8-bit steps."
                             : "Interior and edge: the 8-bit frame, in 8-bit steps.")
       << "\" at screen 0.5,0.972 center font ',10'\n"
       << "unset key\n";
    {
        // The key of every panel (all panels use the same styles), as one row of points with
        // labels under the title: gnuplot's own key cannot be wider than one panel.
        std::vector<std::pair<std::string, std::string>> entries;  // title, point style
        for (const FamilyStyle& st : kStyles)
            if (std::find(families.begin(), families.end(), st.family) != families.end())
                entries.emplace_back(st.title, "pt " + std::to_string(st.point) + " ps 1.3 lc rgb '" + st.colour + "'");
        entries.emplace_back("Pareto front (dashed)", "pt 6 ps 1.8 lc rgb 'black'");
        const std::size_t per_row = 4;
        for (std::size_t i = 0; i < entries.size(); ++i) {
            const double x = 0.14 + 0.2 * double(i % per_row), y = 0.948 - 0.012 * double(i / per_row);
            gp << "set label " << 10 + i << " '" << gp_text(entries[i].first) << "' at screen " << x << "," << y
               << " left point " << entries[i].second << " offset 1.2,0 font ',10'\n";
        }
    }
    gp << "set logscale xy\nset grid xtics ytics lc rgb '#dddddd'\n"
       << "set format x '%g'\nset format y '%g'\n"
       << "set xlabel 'median frame time (ms)' offset 0,0.5\n";
    bool keyed = false;
    for (const Panel& panel : panels) {
                const std::string& scene = panel.scene;
                const std::string& size = panel.size;
                const bool is_edge = panel.is_edge;
                std::vector<std::string> parts;
                for (const std::string& family : families) {
                    std::vector<const Row*> rows;
                    for (const Row& r : result.rows)
                        if (r.scene == scene && size_text(r.size) == size && r.config.family() == family) rows.push_back(&r);
                    if (rows.empty()) continue;
                    std::sort(rows.begin(), rows.end(),
                              [](const Row* a, const Row* b) { return a->config.segments < b->config.segments; });
                    const int index = begin_block(scene + " " + size + " " + family + (is_edge ? " edge" : " interior"));
                    for (const Row* r : rows) {
                        std::snprintf(line, sizeof line, "%.5g %.5g\n", r->frame_ms, metric(*r, is_edge, result.has_linear));
                        data << line;
                    }
                    const FamilyStyle* st = style_of(family);
                    std::ostringstream p;
                    p << "'accuracy-plot.dat' index " << index << " using 1:2 with linespoints lw 1.5 lc rgb '"
                      << (st ? st->colour : "#7f7f7f") << "' pt " << (st ? st->point : 1) << " ps 1.1 notitle";
                    parts.push_back(p.str());
                }
                std::vector<const Row*> front;
                for (const Row& r : result.rows)
                    if (r.scene == scene && size_text(r.size) == size && (is_edge ? r.pareto_edge : r.pareto_interior))
                        front.push_back(&r);
                std::sort(front.begin(), front.end(), [](const Row* a, const Row* b) { return a->frame_ms < b->frame_ms; });
                if (!front.empty()) {
                    const int index = begin_block(scene + " " + size + (is_edge ? " edge" : " interior") + " Pareto front");
                    // Labelled: the first point, the last, and each that improves on the last
                    // labelled one by 15 % or more (a flat stretch of the front gets no row of labels).
                    double labelled = 0.0;
                    for (std::size_t i = 0; i < front.size(); ++i) {
                        const double m = metric(*front[i], is_edge, result.has_linear);
                        const bool label = i == 0 || i + 1 == front.size() || m <= 0.85 * labelled;
                        if (label) labelled = m;
                        std::snprintf(line, sizeof line, "%.5g %.5g \"%s\"\n", front[i]->frame_ms, m,
                                      label ? short_label(front[i]->config).c_str() : "");
                        data << line;
                    }
                    std::ostringstream p;
                    p << "'accuracy-plot.dat' index " << index
                      << " using 1:2 with linespoints dt 2 lw 1 lc rgb 'black' pt 6 ps 1.8 notitle";
                    // Labels alternate above and below the front so that neighbours do not overlap.
                    p << ", 'accuracy-plot.dat' index " << index
                      << " every 2::0 using 1:2:3 with labels left offset 0.7,0.7 font ',8' notitle"
                      << ", 'accuracy-plot.dat' index " << index
                      << " every 2::1 using 1:2:3 with labels right offset -0.7,-0.7 font ',8' notitle";
                    parts.push_back(p.str());
                }
                const bool floor = std::find(scenes.begin(), scenes.end(), scene) == scenes.end();
                const auto [x_lo, x_hi] = x_range[floor ? 1 : 0];
                const auto [y_lo, y_hi] = y_range[floor ? 2 : is_edge ? 1 : 0];
                gp << "set xrange [" << x_lo << ":" << x_hi << "]\n";
                gp << "set title '" << gp_text(scene) << ", " << size << ": " << (is_edge ? "edge" : "interior")
                   << " pixels'\n"
                   << "set yrange [" << y_lo << ":" << y_hi << "]\n"
                   << "set ylabel '" << (is_edge ? "edge RMS error (8-bit units)"
                                          : result.has_linear ? "interior RMS error (linear units)"
                                                              : "interior RMS error (8-bit units)")
                   << "' offset 1,0\n";
                // Linear interior panels: a dotted line at one 8-bit step (1/255), where the range has it.
                if (!is_edge && result.has_linear && y_lo < 1.0 / 255.0)
                    gp << "set format y '%.0e'\nset arrow 1 from graph 0, first " << 1.0 / 255.0
                       << " to graph 1, first " << 1.0 / 255.0 << " nohead dt 3 lw 1.5 lc rgb '#777777'\n"
                       << "set label 3 'one 8-bit step' at graph 0.98, first " << 1.3 / 255.0
                       << " right font ',8' tc rgb '#555555'\n";
                else
                    gp << "unset arrow 1\nunset label 3\nset format y '" << (is_edge || !result.has_linear ? "%g" : "%.0e") << "'\n";
                gp << (keyed ? "unset label 1\nunset label 2\n" : "");  // the title and key: drawn once
                for (std::size_t i = 0; keyed && i < std::size(kStyles) + 1; ++i) gp << "unset label " << 10 + i << "\n";
                keyed = true;
                gp << "plot ";
                for (std::size_t i = 0; i < parts.size(); ++i) gp << (i ? ", \\\n     " : "") << parts[i];
                gp << "\n";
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
    if (std::system(cmd.c_str()) != 0 || !std::filesystem::exists(dir / "accuracy.png")) {
        std::error_code ec;
        std::filesystem::remove(dir / "accuracy.png", ec);  // gnuplot may leave a blank page behind
        return {false, "gnuplot failed: plot skipped (see its messages above; script " + (dir / "accuracy.gp").string() + ")"};
    }
    return {true, "plot: " + (dir / "accuracy.png").string()};
}

}  // namespace lambert::bench
