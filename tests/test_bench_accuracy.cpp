// `lambert bench accuracy --quick` through the real binary, with the validation layer on: it
// must run cleanly and write a CSV whose rows and columns are the expected ones, with finite
// numbers that show what the bench exists to show. Times are never asserted.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/cli.hpp"

namespace {

namespace fs = std::filesystem;

using Result = lambert::test::CliResult;

Result run(const std::string& args) { return lambert::test::run_lambert(args); }

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
    return out;
}

using CsvRow = std::map<std::string, std::string>;

double number(const CsvRow& row, const std::string& column) { return std::strtod(row.at(column).c_str(), nullptr); }

TEST(BenchAccuracy, QuickRunWritesAnHonestReport) {
    const fs::path dir = fs::temp_directory_path() / ("lambert-bench-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const Result r = run("bench accuracy --quick --size 160x90 --validation --out " + dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("validation layer"), std::string::npos) << "the layer is not on: " << r.output;
    // Every message the layer sends is printed as "lambert: validation error|warning: ...", also
    // those sent while the device is destroyed after the exit code was decided.
    EXPECT_EQ(r.output.find("lambert: validation"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("validation message"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(dir / "accuracy.md"));
    EXPECT_TRUE(fs::exists(dir / "accuracy.png") || r.output.find("plot skipped") != std::string::npos) << r.output;

    std::ifstream csv(dir / "accuracy.csv");
    ASSERT_TRUE(csv) << "no accuracy.csv";
    std::string line;
    ASSERT_TRUE(std::getline(csv, line));
    const std::vector<std::string> header = split(line);
    const std::vector<std::string> expected_header = {
        "scene", "width", "height", "config", "shading", "normals", "segments", "rings", "msaa", "triangles", "frames",
        "frame_ms", "wall_ms", "interior_pixels", "interior_max", "interior_rms", "edge_pixels", "edge_max", "edge_rms",
        "background_max", "share_over_1", "pareto_interior", "pareto_edge", "interior_max_linear", "interior_rms_linear",
        "edge_rms_linear", "float_vs_8bit", "interior_mean", "filter", "frame_ms_min", "frame_ms_max"};
    ASSERT_EQ(header, expected_header);
    const std::set<std::string> text_columns = {"scene", "config", "shading", "normals", "filter"};

    std::map<std::string, CsvRow> rows;  // by "scene/config"
    while (std::getline(csv, line)) {
        const std::vector<std::string> cells = split(line);
        ASSERT_EQ(cells.size(), header.size()) << line;
        CsvRow row;
        for (std::size_t i = 0; i < cells.size(); ++i) {
            row[header[i]] = cells[i];
            if (text_columns.count(header[i])) continue;
            char* end = nullptr;
            const double v = std::strtod(cells[i].c_str(), &end);
            EXPECT_TRUE(!cells[i].empty() && *end == '\0' && std::isfinite(v) && v >= 0) << header[i] << " in " << line;
        }
        // The textured floor renders at 64x64 with --quick, fills the frame and has no edges.
        const bool floor = row["filter"] != "none";
        EXPECT_EQ(row["width"], floor ? "64" : "160");
        EXPECT_EQ(row["height"], floor ? "64" : "90");
        EXPECT_GT(number(row, "triangles"), 0) << line;
        EXPECT_GT(number(row, "interior_pixels"), 0) << line;
        if (floor) {
            EXPECT_EQ(number(row, "interior_pixels"), 64 * 64) << line;
            EXPECT_EQ(number(row, "edge_pixels"), 0) << line;
        } else {
            EXPECT_GT(number(row, "edge_pixels"), 0) << line;
        }
        EXPECT_LE(number(row, "interior_mean"), number(row, "interior_rms") + 1e-4) << line;  // mean <= RMS
        EXPECT_LE(number(row, "frame_ms_min"), number(row, "frame_ms")) << line;
        EXPECT_GE(number(row, "frame_ms_max"), number(row, "frame_ms")) << line;
        // The float target holds the values the 8-bit one rounds: within half a step at 1x; with
        // MSAA the 8-bit resolve averages rounded samples, so within a step.
        EXPECT_LE(number(row, "float_vs_8bit"), row["msaa"] == "1" ? 0.5 + 1e-3 : 1.0 + 1e-3) << line;
        // Below one step the 8-bit figures say nothing; the linear ones still do, and cannot be
        // further from the reference than the 8-bit RMS allows: each of the two roundings moves a
        // value by at most half a step, so per channel, and by Minkowski for the RMS, at most 1 step
        // (with MSAA the samples are rounded before the resolve too: 1.5).
        const double slack = row["msaa"] == "1" ? 1.0 : 1.5;
        EXPECT_GT(number(row, "interior_rms_linear"), 0.0) << line;
        EXPECT_LE(number(row, "interior_rms_linear"), (number(row, "interior_rms") + slack) / 255.0 + 1e-6) << line;
        EXPECT_TRUE(rows.emplace(row["scene"] + "/" + row["config"], row).second) << "duplicate row " << line;
    }
    // Every scene in every quick configuration, nothing else.
    std::set<std::string> expected;
    for (const char* scene : {"ellipsoid", "mixed"})
        for (const char* config : {"frag-d-s16-1x", "frag-d-s16-4x", "vert-d-s16-1x", "frag-d-s64-1x", "frag-d-s64-4x",
                                   "vert-d-s64-1x", "vert-d-s64-4x", "frag-a-s64-1x", "frag-b-s64-1x", "frag-c-s64-1x"})
            expected.insert(std::string(scene) + "/" + config);
    for (const char* scene : {"specular-8", "specular-32", "specular-128"})  // the tessellation sweep only
        for (const char* config : {"frag-d-s16-1x", "vert-d-s16-1x", "frag-d-s64-1x", "vert-d-s64-1x"})
            expected.insert(std::string(scene) + "/" + config);
    // The textured floor: one row per filter; the anisotropic ones where the device offers
    // samplerAnisotropy (lavapipe does), both or neither.
    for (const char* scene : {"floor-60", "floor-80", "floor-85"}) {
        for (const char* config : {"tex-nearest", "tex-linear", "tex-bilinear", "tex-trilinear"})
            expected.insert(std::string(scene) + "/" + config);
        EXPECT_EQ(rows.count(std::string(scene) + "/tex-aniso2x"), rows.count(std::string(scene) + "/tex-aniso16x"));
        for (const char* config : {"tex-aniso2x", "tex-aniso16x"})
            if (rows.count(std::string(scene) + "/" + config)) expected.insert(std::string(scene) + "/" + config);
    }
    std::set<std::string> got;
    for (const auto& [key, row] : rows) got.insert(key);
    ASSERT_EQ(got, expected);

    // Mipmaps are what removes the aliasing of a minified checker: against the footprint
    // reference, nearest and linear filtering without mipmaps are several times further off than
    // trilinear at every angle (measured at 64x64: interior RMS 55 / 43 / 5.1 at 60 degrees,
    // 59 / 49 / 2.1 at 85), and linear is closer than nearest. Between levels, trilinear blends
    // where bilinear with the nearest mip jumps: closer at 60 degrees (5.1 against 6.2).
    for (const char* scene : {"floor-60", "floor-80", "floor-85"}) {
        const auto rms = [&](const char* config) { return number(rows.at(std::string(scene) + "/" + config), "interior_rms"); };
        std::printf("[bench] %s interior rms: nearest %.2f, linear %.2f, bilinear %.2f, trilinear %.2f\n", scene,
                    rms("tex-nearest"), rms("tex-linear"), rms("tex-bilinear"), rms("tex-trilinear"));
        EXPECT_GT(rms("tex-nearest"), 5 * rms("tex-trilinear")) << scene;
        EXPECT_GT(rms("tex-linear"), 5 * rms("tex-trilinear")) << scene;
        EXPECT_LT(rms("tex-linear"), rms("tex-nearest")) << scene;
        EXPECT_GT(number(rows.at(std::string(scene) + "/tex-nearest"), "interior_max"), 50) << scene;
    }
    EXPECT_GT(number(rows.at("floor-60/tex-bilinear"), "interior_rms"), 1.1 * number(rows.at("floor-60/tex-trilinear"), "interior_rms"));
    // Anisotropic filtering, where the device offers it, changes the pixels at 60 degrees (on
    // lavapipe for the worse: RMS 10.2 against trilinear's 5.1 at 64x64; docs/accuracy-guide.md).
    if (rows.count("floor-60/tex-aniso16x")) {
        EXPECT_NE(rows.at("floor-60/tex-aniso16x").at("interior_rms"), rows.at("floor-60/tex-trilinear").at("interior_rms"));
    }

    // (a) mat3(model) is wrong on the non-uniformly scaled ellipsoid; (d) is right.
    const CsvRow& a = rows.at("ellipsoid/frag-a-s64-1x");
    const CsvRow& d = rows.at("ellipsoid/frag-d-s64-1x");
    std::printf("[bench] ellipsoid interior: (a) max %s rms %s, (d) max %s rms %s\n", a.at("interior_max").c_str(),
                a.at("interior_rms").c_str(), d.at("interior_max").c_str(), d.at("interior_rms").c_str());
    EXPECT_GT(number(a, "interior_max"), 20);
    EXPECT_GT(number(a, "interior_rms"), 10 * number(d, "interior_rms") + 1);
    // Finer tessellation is measurably closer in linear units, per fragment and per vertex.
    for (const char* family : {"frag-d", "vert-d"}) {
        const double coarse = number(rows.at(std::string("ellipsoid/") + family + "-s16-1x"), "interior_rms_linear");
        const double fine = number(rows.at(std::string("ellipsoid/") + family + "-s64-1x"), "interior_rms_linear");
        std::printf("[bench] ellipsoid %s linear interior rms: 16 segments %.3e, 64 segments %.3e\n", family, coarse, fine);
        EXPECT_LT(fine, 0.5 * coarse) << family;
    }
    // The float columns see below the 8-bit rounding: per fragment at 64 segments the linear RMS
    // is under the RMS that rounding to 8 bits alone adds, 1 / (255 sqrt 12) = 1.13e-3 (measured
    // at 160x90: 5.0e-4).
    EXPECT_LT(number(rows.at("ellipsoid/frag-d-s64-1x"), "interior_rms_linear"), 1.0 / (255.0 * std::sqrt(12.0)));

    // 4x MSAA reduces the edge error against the supersampled reference, in both scenes.
    for (const char* scene : {"ellipsoid", "mixed"}) {
        const double one = number(rows.at(std::string(scene) + "/frag-d-s64-1x"), "edge_rms");
        const double four = number(rows.at(std::string(scene) + "/frag-d-s64-4x"), "edge_rms");
        std::printf("[bench] %s edge rms: 1x %.3f, 4x %.3f\n", scene, one, four);
        EXPECT_LT(four, 0.8 * one) << scene;
    }
    // A highlight is what per-vertex shading gets wrong: at 64 segments per-fragment shading is
    // within a few LSB of the reference at every shininess, per-vertex falls behind as the
    // highlight narrows (measured at 160x90: interior RMS 0.43 / 0.32 / 0.28 per fragment against
    // 1.06 / 1.56 / 2.62 per vertex at shininess 8 / 32 / 128).
    for (const char* scene : {"specular-8", "specular-32", "specular-128"}) {
        const CsvRow& frag = rows.at(std::string(scene) + "/frag-d-s64-1x");
        const CsvRow& vert = rows.at(std::string(scene) + "/vert-d-s64-1x");
        std::printf("[bench] %s interior rms at 64 segments: per fragment %s, per vertex %s\n", scene,
                    frag.at("interior_rms").c_str(), vert.at("interior_rms").c_str());
        EXPECT_LT(number(frag, "interior_rms"), number(vert, "interior_rms")) << scene;
        EXPECT_LE(number(frag, "interior_max"), 3) << scene;
    }
    const CsvRow& frag128 = rows.at("specular-128/frag-d-s64-1x");
    const CsvRow& vert128 = rows.at("specular-128/vert-d-s64-1x");
    EXPECT_GT(number(vert128, "interior_rms"), 3 * number(frag128, "interior_rms"));
    EXPECT_GT(number(vert128, "interior_max"), 10);
    EXPECT_GT(number(vert128, "interior_rms"), number(rows.at("specular-8/vert-d-s64-1x"), "interior_rms"));

    // --plot-from redraws the plot from this CSV, with one data block per curve and front: the
    // rows of the frag-d-1x curve of the ellipsoid's interior panel (linear units) are this CSV's.
    const fs::path replot = dir / "replot";
    const Result p = run("bench accuracy --plot-from " + (dir / "accuracy.csv").string() + " --out " + replot.string());
    EXPECT_TRUE(p.exit_code == 0 || p.output.find("plot skipped") != std::string::npos) << p.output;
    std::ifstream dat(replot / "accuracy-plot.dat");
    ASSERT_TRUE(dat) << p.output;
    std::string block, got_rows;
    for (std::string l; std::getline(dat, l);) {
        if (l.rfind("# ", 0) == 0) block = l;
        else if (block == "# ellipsoid 160x90 frag-d-1x interior" && !l.empty()) got_rows += l + "\n";
    }
    char want[128];
    std::string want_rows;
    for (const char* config : {"frag-d-s16-1x", "frag-d-s64-1x"}) {
        const CsvRow& row = rows.at(std::string("ellipsoid/") + config);
        std::snprintf(want, sizeof want, "%.5g %.5g\n", number(row, "frame_ms"), std::max(1e-6, number(row, "interior_rms_linear")));
        want_rows += want;
    }
    EXPECT_EQ(got_rows, want_rows);

    // The level-of-detail rows: the full sphere and two bounds, fewer triangles for the larger
    // bound, no error for the full mesh against itself, some for the simplified ones, and their
    // table in accuracy.md.
    std::ifstream lod(dir / "lod.csv");
    ASSERT_TRUE(lod) << "no lod.csv";
    ASSERT_TRUE(std::getline(lod, line));
    const std::vector<std::string> lod_header = split(line);
    std::vector<CsvRow> lod_rows;
    for (std::string l; std::getline(lod, l);) {
        const std::vector<std::string> cells = split(l);
        ASSERT_EQ(cells.size(), lod_header.size()) << l;
        CsvRow row;
        for (std::size_t i = 0; i < cells.size(); ++i) row[lod_header[i]] = cells[i];
        for (const char* c : {"triangles", "frame_ms", "frame_lo_ms", "frame_hi_ms", "mean_error", "share_over_1"})
            EXPECT_TRUE(std::isfinite(number(row, c))) << c << " in " << l;
        lod_rows.push_back(row);
    }
    ASSERT_EQ(lod_rows.size(), 3u);
    EXPECT_EQ(number(lod_rows[0], "bound_px"), 0.0);
    EXPECT_EQ(number(lod_rows[0], "max_error"), 0.0);
    EXPECT_EQ(number(lod_rows[0], "triangles"), number(lod_rows[0], "full_triangles"));
    EXPECT_LT(number(lod_rows[1], "triangles"), 0.5 * number(lod_rows[0], "triangles"));
    EXPECT_LT(number(lod_rows[2], "triangles"), number(lod_rows[1], "triangles"));
    EXPECT_GT(number(lod_rows[1], "mean_error"), 0.0);
    EXPECT_LE(number(lod_rows[0], "frame_lo_ms"), number(lod_rows[0], "frame_ms"));
    std::ifstream md(dir / "accuracy.md");
    const std::string report((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
    EXPECT_NE(report.find("## Level of detail"), std::string::npos);
    fs::remove_all(dir);
}

TEST(BenchAccuracy, PlotFromABadCsvNamesTheLineAndColumn) {
    const fs::path dir = fs::temp_directory_path() / ("lambert-bench-bad-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    {
        std::ofstream csv(dir / "accuracy.csv");
        csv << "scene,width,height,config,shading,normals,segments,rings,msaa,triangles,frames,frame_ms,wall_ms,"
               "interior_pixels,interior_max,interior_rms,edge_pixels,edge_max,edge_rms,background_max,share_over_1,"
               "pareto_interior,pareto_edge\n"
            << "ellipsoid,160,90,frag-d-s16-1x,fragment,d,16,8,1,224,2,0.5,0.6,100,3,0.5,20,9,4.5,0,0.1,1,1\n"
            << "ellipsoid,160,90,frag-d-s64-1x,fragment,d,64,32,1,3968,2,fast,0.6,100,3,0.5,20,9,4.5,0,0.1,1,1\n";
    }
    const Result r = run("bench accuracy --plot-from " + (dir / "accuracy.csv").string() + " --out " + (dir / "out").string());
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("accuracy.csv:3: column frame_ms: 'fast' is not a number"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out" / "accuracy.png"));
    fs::remove_all(dir);
}

}  // namespace
