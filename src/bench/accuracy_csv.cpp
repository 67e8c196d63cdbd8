#include "bench/accuracy_csv.hpp"

#include <charconv>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace lambert::bench {
namespace {

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, ',')) out.push_back(field);
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
}

}  // namespace

BenchResult read_csv(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path.string() + ": cannot open for reading");
    std::string line;
    if (!std::getline(in, line)) throw std::runtime_error(path.string() + ": empty, expected the header line");
    std::map<std::string, std::size_t> column;
    const std::vector<std::string> header = split(line);
    for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;

    BenchResult result;
    result.device = "as read from " + path.filename().string();
    result.time_source = "frame_ms column";
    result.has_linear = column.count("interior_rms_linear") != 0;
    int line_no = 1;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty()) continue;
        const std::vector<std::string> fields = split(line);
        auto fail = [&](const std::string& name, const std::string& why) {
            return std::runtime_error(path.string() + ":" + std::to_string(line_no) + ": column " + name + ": " + why);
        };
        auto text = [&](const std::string& name) -> const std::string& {
            const auto it = column.find(name);
            if (it == column.end()) throw fail(name, "not in the header");
            if (it->second >= fields.size()) throw fail(name, "missing (the line has " + std::to_string(fields.size()) + " fields)");
            return fields[it->second];
        };
        auto number = [&](const std::string& name) {
            const std::string& s = text(name);
            char* end = nullptr;
            const double v = std::strtod(s.c_str(), &end);
            if (s.empty() || end != s.c_str() + s.size()) throw fail(name, "'" + s + "' is not a number");
            return v;
        };
        auto count = [&](const std::string& name) {
            const std::string& s = text(name);
            uint32_t v = 0;
            const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
            if (ec != std::errc() || end != s.data() + s.size()) throw fail(name, "'" + s + "' is not a whole number");
            return v;
        };

        Row r;
        r.scene = text("scene");
        r.size = Extent{count("width"), count("height")};
        r.config.segments = count("segments");
        r.config.samples = count("msaa");
        const std::string& shading = text("shading");
        const std::string& method = text("normals");
        if (shading != "fragment" && shading != "vertex") throw fail("shading", "'" + shading + "' is not fragment or vertex");
        if (shading == "vertex") {
            if (method != "d") throw fail("normals", "per-vertex rows use (d), not '" + method + "'");
            r.config.variant = Variant::Gouraud;
        } else if (method == "a") {
            r.config.variant = Variant::Rigid;
        } else if (method == "b") {
            r.config.variant = Variant::FloatInverse;
        } else if (method == "c") {
            r.config.variant = Variant::ShaderInverse;
        } else if (method == "d") {
            r.config.variant = Variant::Full;
        } else {
            throw fail("normals", "'" + method + "' is not a, b, c or d");
        }
        r.triangles = count("triangles");
        result.frames = int(count("frames"));
        r.frame_ms = number("frame_ms");
        r.wall_ms = number("wall_ms");
        r.frame_ms_min = column.count("frame_ms_min") != 0 ? number("frame_ms_min") : r.frame_ms;
        r.frame_ms_max = column.count("frame_ms_max") != 0 ? number("frame_ms_max") : r.frame_ms;
        r.errors.interior_pixels = count("interior_pixels");
        r.errors.interior_max = int(count("interior_max"));
        r.errors.interior_rms = number("interior_rms");
        r.errors.edge_pixels = count("edge_pixels");
        r.errors.edge_max = int(count("edge_max"));
        r.errors.edge_rms = number("edge_rms");
        r.errors.background_max = int(count("background_max"));
        r.errors.share_over_1 = number("share_over_1");
        if (column.count("interior_rms_linear") != 0) {  // written since the float target exists
            r.linear.interior_max = number("interior_max_linear");
            r.linear.interior_rms = number("interior_rms_linear");
            r.linear.edge_rms = number("edge_rms_linear");
            r.float_vs_8bit = number("float_vs_8bit");
        }
        if (column.count("interior_mean") != 0) r.errors.interior_mean = number("interior_mean");
        if (column.count("filter") != 0 && text("filter") != "none") {  // the textured floor's rows
            const std::optional<Filter> f = filter_from_key(text("filter"));
            if (!f) throw fail("filter", "'" + text("filter") + "' is not none or a filter of the bench");
            r.config.filter = *f;
        }
        r.pareto_interior = count("pareto_interior") != 0;
        r.pareto_edge = count("pareto_edge") != 0;
        result.rows.push_back(r);
    }
    if (result.rows.empty()) throw std::runtime_error(path.string() + ": no rows after the header");
    return result;
}

}  // namespace lambert::bench
