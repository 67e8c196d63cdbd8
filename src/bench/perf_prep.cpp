#include "bench/perf_prep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "bench/frame_timer.hpp"
#include "bench/perf_process.hpp"
#include "scene/scene_file.hpp"
#include "scene/scene_source.hpp"

namespace lambert::bench {
namespace {

namespace fs = std::filesystem;

struct PrepCase {
    std::string label;
    fs::path file;
    uint64_t triangles = 0;   // drawn, from an in-process load
    double mesh_mb = 0.0;     // vertex + index data of the loaded meshes (positions, normals, colours, uint32 indices)
    double file_mb = 0.0;
    std::map<std::string, std::vector<double>> ms;  // --timings stage -> one value per run
    std::vector<double> wall, rss;
    std::vector<double> prep_rss;  // VmHWM at the end of upload + pipeline: before the first frame is drawn
};

std::string count_label(uint64_t n) {
    char buf[32];
    if (n >= 1000000) std::snprintf(buf, sizeof buf, "%.1fM", double(n) / 1e6);
    else if (n >= 1000) std::snprintf(buf, sizeof buf, "%.0fk", double(n) / 1e3);
    else std::snprintf(buf, sizeof buf, "%llu", static_cast<unsigned long long>(n));
    return buf;
}

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

// A closed tube of `segments` x `rings` quads (2 triangles each), as positions and triangles.
void tube(uint32_t segments, uint32_t rings, std::vector<float>& pos, std::vector<uint32_t>& tris) {
    const double pi = 3.141592653589793;
    for (uint32_t r = 0; r < rings; ++r)
        for (uint32_t s = 0; s < segments; ++s) {
            const double t = 2 * pi * r / rings, p = 2 * pi * s / segments, big = 1 + 0.4 * std::cos(p);
            pos.insert(pos.end(), {float(big * std::cos(t)), float(0.4 * std::sin(p)), float(big * std::sin(t))});
        }
    for (uint32_t r = 0; r < rings; ++r)
        for (uint32_t s = 0; s < segments; ++s) {
            const uint32_t a = r * segments + s, b = ((r + 1) % rings) * segments + s,
                           c = ((r + 1) % rings) * segments + (s + 1) % segments, d = r * segments + (s + 1) % segments;
            tris.insert(tris.end(), {a, d, b, d, c, b});
        }
}

// The bunny's form: "v x y z" lines (%.6g), then "f a b c" (1-based), no normals (flat).
void write_obj(const fs::path& path, uint32_t segments, uint32_t rings) {
    std::vector<float> pos;
    std::vector<uint32_t> tris;
    tube(segments, rings, pos, tris);
    std::string text;
    char line[96];
    for (std::size_t i = 0; i < pos.size(); i += 3) {
        const int n = std::snprintf(line, sizeof line, "v %.6g %.6g %.6g\n", pos[i], pos[i + 1], pos[i + 2]);
        text.append(line, std::size_t(n));
    }
    for (std::size_t i = 0; i < tris.size(); i += 3) {
        const int n = std::snprintf(line, sizeof line, "f %u %u %u\n", tris[i] + 1, tris[i + 1] + 1, tris[i + 2] + 1);
        text.append(line, std::size_t(n));
    }
    std::ofstream(path, std::ios::binary) << text;
}

// One mesh: POSITION, NORMAL (the tube's radial direction, unnormalized is refused: normalized
// here) and uint32 indices in one buffer.
void write_glb(const fs::path& path, uint32_t segments, uint32_t rings) {
    std::vector<float> pos, nrm;
    std::vector<uint32_t> tris;
    tube(segments, rings, pos, tris);
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
    for (std::size_t i = 0; i < pos.size(); i += 3) {
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], pos[i + std::size_t(k)]);
            hi[k] = std::max(hi[k], pos[i + std::size_t(k)]);
        }
        const double x = pos[i], z = pos[i + 2], ring = std::sqrt(x * x + z * z);
        const double cx = x / ring, cz = z / ring;  // centre of the tube's circle at this vertex
        double n[3] = {x - cx, pos[i + 1], z - cz};
        const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        nrm.insert(nrm.end(), {float(n[0] / len), float(n[1] / len), float(n[2] / len)});
    }
    const std::size_t pb = pos.size() * 4, nb = nrm.size() * 4, ib = tris.size() * 4;
    const std::string json =
        "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}],"
        "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0,\"NORMAL\":1},\"indices\":2}]}],"
        "\"buffers\":[{\"byteLength\":" + std::to_string(pb + nb + ib) + "}],\"bufferViews\":["
        "{\"buffer\":0,\"byteOffset\":0,\"byteLength\":" + std::to_string(pb) + "},"
        "{\"buffer\":0,\"byteOffset\":" + std::to_string(pb) + ",\"byteLength\":" + std::to_string(nb) + "},"
        "{\"buffer\":0,\"byteOffset\":" + std::to_string(pb + nb) + ",\"byteLength\":" + std::to_string(ib) + "}],"
        "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":" + std::to_string(pos.size() / 3) +
        ",\"type\":\"VEC3\",\"min\":[" + std::to_string(lo[0]) + "," + std::to_string(lo[1]) + "," + std::to_string(lo[2]) +
        "],\"max\":[" + std::to_string(hi[0]) + "," + std::to_string(hi[1]) + "," + std::to_string(hi[2]) + "]},"
        "{\"bufferView\":1,\"componentType\":5126,\"count\":" + std::to_string(nrm.size() / 3) + ",\"type\":\"VEC3\"},"
        "{\"bufferView\":2,\"componentType\":5125,\"count\":" + std::to_string(tris.size()) + ",\"type\":\"SCALAR\"}]}";
    std::string padded = json;
    while (padded.size() % 4) padded += ' ';
    auto u32 = [](std::string& s, uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); };
    std::string out;
    u32(out, 0x46546C67u);  // "glTF"
    u32(out, 2);
    u32(out, uint32_t(12 + 8 + padded.size() + 8 + pb + nb + ib));
    u32(out, uint32_t(padded.size()));
    u32(out, 0x4E4F534Au);  // "JSON"
    out += padded;
    u32(out, uint32_t(pb + nb + ib));
    u32(out, 0x004E4942u);  // "BIN\0"
    out.append(reinterpret_cast<const char*>(pos.data()), pb);
    out.append(reinterpret_cast<const char*>(nrm.data()), nb);
    out.append(reinterpret_cast<const char*>(tris.data()), ib);
    std::ofstream(path, std::ios::binary) << out;
}

// Counts what the importer produces: triangles and the bytes of vertex and index data.
void measure_mesh(PrepCase& c) {
    const Scene s = load_scene(c.file.string(), SceneFileOptions{});
    std::size_t bytes = 0;
    c.triangles = 0;
    for (const Mesh& m : s.meshes)
        bytes += (m.positions.size() + m.normals.size() + m.colors.size()) * 12 + m.indices.size() * 4;
    for (const Draw& d : s.draws) c.triangles += s.meshes[d.mesh].indices.size() / 3;
    c.mesh_mb = double(bytes) / 1e6;
    c.file_mb = double(fs::file_size(c.file)) / 1e6;
}

double ns_per_tri(double ms, uint64_t tris) { return tris ? ms * 1e6 / double(tris) : NAN; }

std::string range_text(const std::vector<double>& v, const char* f) {
    if (v.empty()) return "";
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    return fmt(f, *lo) + "–" + fmt(f, *hi);
}

}  // namespace

void run_prep_rows(const PerfOptions& o, PerfResult& result, std::FILE* log) {
    const fs::path dir = o.out / "prep";
    fs::create_directories(dir);
    // (segments, rings) of the spheres: 2 * segments * (rings - 1) triangles.
    struct Sphere { uint32_t segments, rings; };
    std::vector<Sphere> spheres = {{32, 17}, {72, 71}, {256, 197}, {1024, 489}, {2048, 977}, {4096, 1022}};
    std::vector<PrepCase> cases;
    for (const Sphere& s : spheres) {
        const uint64_t tris = 2ull * s.segments * (s.rings - 1);
        if (tris > o.prep_max_triangles || (o.quick && tris > 2000)) continue;
        PrepCase c;
        c.label = "sphere " + count_label(tris);
        c.file = dir / ("sphere-" + std::to_string(tris) + ".json");
        std::ofstream(c.file) << "{\"lambert\": 1, \"nodes\": [{\"mesh\": {\"type\": \"sphere\", \"segments\": "
                              << s.segments << ", \"rings\": " << s.rings << "}}]}\n";
        cases.push_back(c);
    }
    // OBJ (the bunny's form) and glb tubes: segments x rings x 2 triangles.
    for (const Sphere& t : std::vector<Sphere>{{50, 10}, {224, 224}, {708, 707}}) {
        const uint64_t tris = 2ull * t.segments * t.rings;
        if (tris > o.prep_max_triangles || (o.quick && tris > 2000)) continue;
        PrepCase obj;
        obj.label = "OBJ " + count_label(tris);
        obj.file = dir / ("tube-" + std::to_string(tris) + ".obj");
        write_obj(obj.file, t.segments, t.rings);
        cases.push_back(obj);
        PrepCase glb;
        glb.label = "glb " + count_label(tris);
        glb.file = dir / ("tube-" + std::to_string(tris) + ".glb");
        write_glb(glb.file, t.segments, t.rings);
        cases.push_back(glb);
    }
    const fs::path bunny = "/usr/share/glmark2/models/bunny.obj";
    if (!o.quick && fs::exists(bunny)) {
        PrepCase c;
        c.label = "bunny.obj";
        c.file = bunny;
        cases.push_back(c);
    } else if (!o.quick) {
        result.skipped.push_back("prep: glmark2's bunny.obj (Debian glmark2-data) is not installed: no OBJ import MB/s row");
    }
    for (PrepCase& c : cases) measure_mesh(c);

    const std::string size = std::to_string(o.size.width) + "x" + std::to_string(o.size.height);
    const fs::path png = dir / "frame.png";
    std::vector<double> floor_rss, floor_wall;
    const int runs = std::min(o.runs, 3);  // whole processes of up to 8.4M triangles: three are enough
    for (int run = 0; run < runs; ++run) {
        const ProcessResult f = run_process({o.lambert.string(), "render", "clear", "--size", size, "-o", png.string()});
        floor_rss.push_back(f.max_rss_mb);
        floor_wall.push_back(f.wall_ms);
        for (PrepCase& c : cases) {
            std::vector<std::string> argv = {o.lambert.string(), "render", c.file.string(), "--timings", "--size", size,
                                             "-o", png.string()};
            if (!o.device.empty()) argv.insert(argv.end(), {"--device", o.device});
            const ProcessResult r = run_process(argv);
            if (r.exit_code != 0) {
                result.skipped.push_back("prep " + c.label + ": lambert render exited " + std::to_string(r.exit_code) +
                                         ": " + r.output.substr(0, 300));
                c.wall.clear();
                break;
            }
            for (std::size_t at = r.output.find("timings: "); at != std::string::npos;
                 at = r.output.find("timings: ", at + 1)) {
                const std::size_t eol = std::min(r.output.find('\n', at), r.output.size());
                const std::string line = r.output.substr(at + 9, eol - at - 9);
                const std::size_t ms = line.rfind(" ms");
                const std::size_t num = line.find_last_of(' ', ms - 1);
                if (ms == std::string::npos || num == std::string::npos) continue;
                std::string stage = line.substr(0, num);
                stage.erase(stage.find_last_not_of(' ') + 1);
                stage.erase(0, stage.find_first_not_of(' '));
                c.ms[stage].push_back(std::stod(line.substr(num + 1, ms - num - 1)));
                const std::size_t peak = line.find(" peak ", ms);
                if (stage == "upload + pipeline" && peak != std::string::npos) c.prep_rss.push_back(std::stod(line.substr(peak + 6)));
            }
            c.wall.push_back(r.wall_ms);
            c.rss.push_back(r.max_rss_mb);
        }
    }
    // The floor of the peak-memory rows: the smallest sphere, which builds the same pipeline (the
    // clear scene builds none, and lavapipe's compiled shaders take some 13 MB).
    double rss0 = median(floor_rss), prep0 = NAN;
    std::string floor_name = "the clear scene";
    if (!cases.empty() && !cases.front().rss.empty()) {
        rss0 = median(cases.front().rss);
        floor_name = cases.front().label;
        if (!cases.front().prep_rss.empty()) prep0 = median(cases.front().prep_rss);
    }
    result.rows.push_back({"prep", "clear scene (no mesh): one-shot total", median(floor_wall), "", NAN, NAN, "ms",
                           "range " + range_text(floor_wall, "%.0f") + " ms; VmHWM " + fmt("%.1f", median(floor_rss)) +
                               " MB; peak memory rows are over " + floor_name + "'s VmHWM, " + fmt("%.1f", rss0) + " MB"});
    std::fprintf(log, "prep (%s, %d runs, medians): triangles | parse+load | mesh upload | upload+pipeline | first frame | "
                      "total | peak over %s / mesh data\n", size.c_str(), runs, floor_name.c_str());

    double worst_ns = 0.0, worst_mem = 0.0, big_ms = NAN, bunny_mbps = NAN;
    std::string worst_ns_case, worst_mem_case;
    uint64_t biggest = 0;
    for (const PrepCase& c : cases) {
        if (c.wall.empty()) continue;
        const auto stage = [&](const char* name) {
            const auto it = c.ms.find(name);
            return it == c.ms.end() ? std::vector<double>{} : it->second;
        };
        const std::vector<double> load = stage("parse + load"), upload = stage("upload + pipeline"),
                                  mesh = stage("of which mesh upload"), first = stage("first frame (incl. readback)");
        std::vector<double> prep;  // parse + load + mesh upload: the pipeline build does not grow with the mesh
        for (std::size_t i = 0; i < std::min(load.size(), mesh.size()); ++i) prep.push_back(load[i] + mesh[i]);
        const std::string tri = ", " + count_label(c.triangles) + " tris";
        const auto add = [&](const std::string& what, const std::vector<double>& v, const std::string& extra) {
            result.rows.push_back({"prep", c.label + ": " + what, median(v), "", NAN, NAN, "ms",
                                   fmt("%.0f", ns_per_tri(median(v), c.triangles)) + " ns/tri" + tri + "; range " +
                                       range_text(v, "%.1f") + " ms" + extra});
        };
        add("parse + load", load, c.label == "bunny.obj" ? "; " + fmt("%.1f", c.file_mb) + " MB file" : "");
        add("upload + pipeline", upload, "");
        add("mesh upload", mesh, "; vertex-cache order, bounds, closed-mesh analysis");
        add("parse + load + mesh upload", prep, "");
        add("first frame", first, "");
        add("one-shot total", c.wall, "; whole process, wall");
        // VmHWM moves by a few hundred kB between runs: a small case can land below the floor.
        const double over = std::max(0.0, median(c.rss) - rss0);
        result.rows.push_back({"prep", c.label + ": peak memory over the floor", over,
                               "vertex + index data", c.mesh_mb, ratio_of(over, c.mesh_mb), "MB",
                               "VmHWM " + fmt("%.1f", median(c.rss)) + " MB (range " + range_text(c.rss, "%.1f") + ")"});
        // The same before the first frame: the preparation's own peak, without the memory
        // lavapipe bins the frame's triangles into (which grows with the triangles drawn).
        const double prep_over = c.prep_rss.empty() ? NAN : std::max(0.0, median(c.prep_rss) - prep0);
        if (std::isfinite(prep_over))
            result.rows.push_back({"prep", c.label + ": peak memory before the first frame, over the floor", prep_over,
                                   "vertex + index data", c.mesh_mb, ratio_of(prep_over, c.mesh_mb), "MB",
                                   "VmHWM at the end of upload + pipeline " + fmt("%.1f", median(c.prep_rss)) + " MB (range " +
                                       range_text(c.prep_rss, "%.1f") + ")"});
        const double ns = ns_per_tri(median(prep), c.triangles);
        std::fprintf(log, "prep %-10s %9llu | %7.1f | %7.1f | %7.1f | %7.1f | %6.0f ms | %6.1f / %6.1f MB (%.2fx) | "
                          "%.0f ns/tri; before the first frame %.1f MB (%.2fx)\n",
                     c.label.c_str(), static_cast<unsigned long long>(c.triangles), median(load), median(mesh),
                     median(upload), median(first), median(c.wall), over, c.mesh_mb, over / c.mesh_mb, ns, prep_over,
                     prep_over / c.mesh_mb);
        if (c.triangles >= 1000 && ns > worst_ns) {
            worst_ns = ns;
            worst_ns_case = c.label;
        }
        if (c.triangles >= 100000 && over / c.mesh_mb > worst_mem) {
            worst_mem = over / c.mesh_mb;
            worst_mem_case = c.label;
        }
        if (c.label.rfind("sphere", 0) == 0 && c.triangles > biggest) {
            biggest = c.triangles;
            big_ms = median(prep);
        }
        if (c.label == "bunny.obj") bunny_mbps = c.file_mb / (median(load) / 1e3);
    }
    // Goal rows in the form of bench/perf_goals.hpp's: the note ends "goal <= L: met" or "not met".
    const auto goal = [&](const std::string& name, double value, const std::string& unit, bool met, const std::string& note) {
        result.rows.push_back({"goal", name, value, "", NAN, NAN, unit, note + "; goal: " + (met ? "met" : "not met")});
        std::fprintf(log, "goal 2: %s: %s (%.1f %s; %s)\n", name.c_str(), met ? "met" : "not met", value, unit.c_str(),
                     note.c_str());
    };
    if (!worst_ns_case.empty())
        goal("parse + load + upload <= 100 ns/tri at every size", worst_ns, "ns/tri", worst_ns <= 100.0,
             "the worst case is " + worst_ns_case + " (the mesh upload; the pipeline build, which does not grow "
             "with the mesh, is in the upload + pipeline rows)");
    if (biggest >= 8000000)
        goal("the 8.4M-triangle sphere prepared in under 0.85 s", big_ms, "ms", big_ms < 850.0,
             count_label(biggest) + " triangles");
    if (!worst_mem_case.empty())
        goal("peak memory <= 1.5x the vertex + index data (100k tris and up)", worst_mem, "x", worst_mem <= 1.5,
             "the worst case is " + worst_mem_case);
    if (std::isfinite(bunny_mbps))
        goal("OBJ import >= 150 MB/s (bunny.obj parse + load)", bunny_mbps, "MB/s", bunny_mbps >= 150.0,
             "parse + load of glmark2's 2.4 MB bunny.obj");
}

}  // namespace lambert::bench
