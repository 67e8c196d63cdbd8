#include "bench/accuracy_lod.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "bench/accuracy_scenes.hpp"
#include "bench/frame_timer.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "scene/mesh_lod.hpp"
#include "vk/context.hpp"

namespace lambert::bench {
namespace {

struct Pending {
    LodRow row;
    Scene scene;
    std::unique_ptr<Renderer> renderer;
    std::vector<double> ms;
};

// The errors of `img` against `full`, both RGBA8 of one size (alpha ignored).
void measure(const ImageView8& full, const ImageView8& img, LodRow& row) {
    uint64_t sum = 0, over = 0;
    int worst = 0;
    for (uint32_t y = 0; y < full.height; ++y)
        for (uint32_t x = 0; x < full.width; ++x) {
            int pixel_worst = 0;
            for (int c = 0; c < 3; ++c) {
                const int d = std::abs(int(full.pixel(x, y)[c]) - int(img.pixel(x, y)[c]));
                sum += uint64_t(d);
                pixel_worst = std::max(pixel_worst, d);
            }
            worst = std::max(worst, pixel_worst);
            over += pixel_worst > 1 ? 1u : 0u;
        }
    const double pixels = double(full.width) * full.height;
    row.max_error = worst;
    row.mean_error = double(sum) / (3.0 * pixels);
    row.share_over_1 = double(over) / pixels;
}

std::string size_text(Extent e) { return std::to_string(e.width) + "x" + std::to_string(e.height); }

}  // namespace

std::vector<double> lod_bounds(bool quick) {
    return quick ? std::vector<double>{1.0, 4.0} : std::vector<double>{0.25, 0.5, 1.0, 2.0, 4.0};
}

std::vector<LodRow> run_lod_rows(const vk::Context& ctx, const std::vector<LodModel>& models, Extent size, bool quick,
                                 int warmup, int frames, std::FILE* progress) {
    std::vector<LodRow> rows;
    FrameTimer timer(ctx);
    HeadlessFrames images(ctx, size);
    for (const LodModel& model : models) {
        std::vector<double> bounds{0.0};
        for (const double b : lod_bounds(quick)) bounds.push_back(b);
        std::vector<Pending> pending;
        std::vector<uint8_t> full;  // the full mesh's frame
        for (const double bound : bounds) {
            Pending p;
            p.scene = model.scene;
            p.row.model = model.name;
            p.row.size = size;
            p.row.bound_px = bound;
            p.row.full_triangles = triangle_count(model.scene);
            if (bound > 0.0) {
                const auto t0 = std::chrono::steady_clock::now();
                simplify_for_lod(p.scene, bound, LodView{p.scene.camera, size, false});
                p.row.simplify_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            }
            p.row.triangles = triangle_count(p.scene);
            p.renderer = std::make_unique<Renderer>(ctx, images.target().format());
            p.renderer->set_scene(p.scene);
            for (int i = 0; i < std::max(1, warmup); ++i) timer.frame(images.loop(), *p.renderer, p.scene.camera);
            const ImageView8 img = images.pixels();
            if (bound == 0.0) {
                full.resize(std::size_t(4) * img.width * img.height);
                for (uint32_t y = 0; y < img.height; ++y)
                    std::copy_n(img.pixel(0, y), std::size_t(4) * img.width, full.data() + std::size_t(4) * img.width * y);
            }
            measure(ImageView8{full.data(), img.width, img.height, std::size_t(4) * img.width}, img, p.row);
            pending.push_back(std::move(p));
        }
        for (int round = 0; round < std::max(1, frames); ++round)
            for (Pending& p : pending) {
                const FrameTime t = timer.frame(images.loop(), *p.renderer, p.scene.camera);
                p.ms.push_back(timer.has_timestamps() ? t.gpu_ms : t.wall_ms);
            }
        for (Pending& p : pending) {
            p.row.frame_ms = median(p.ms);
            const auto [lo, hi] = std::minmax_element(p.ms.begin(), p.ms.end());
            p.row.frame_lo_ms = *lo;
            p.row.frame_hi_ms = *hi;
            if (progress)
                std::fprintf(progress,
                             "[lod %s %s] %-8s %9llu triangles %9.2f ms (%.2f-%.2f)  max %3d mean %.4f  >1 LSB %.4f%%\n",
                             p.row.model.c_str(), size_text(size).c_str(),
                             p.row.bound_px == 0.0 ? "full" : (std::to_string(p.row.bound_px).substr(0, 4) + " px").c_str(),
                             static_cast<unsigned long long>(p.row.triangles), p.row.frame_ms, p.row.frame_lo_ms,
                             p.row.frame_hi_ms, p.row.max_error, p.row.mean_error, 100.0 * p.row.share_over_1);
            rows.push_back(p.row);
        }
    }
    // The front of (frame time, mean error) per model: no row of the model is at least as fast
    // and as accurate and better in one.
    for (LodRow& r : rows) {
        r.pareto = true;
        for (const LodRow& o : rows)
            if (&o != &r && o.model == r.model && o.frame_ms <= r.frame_ms && o.mean_error <= r.mean_error &&
                (o.frame_ms < r.frame_ms || o.mean_error < r.mean_error))
                r.pareto = false;
    }
    return rows;
}

void write_lod_csv(const std::filesystem::path& path, const std::vector<LodRow>& rows) {
    std::ofstream out(path);
    out << "model,width,height,bound_px,triangles,full_triangles,simplify_ms,frame_ms,frame_lo_ms,frame_hi_ms,"
           "max_error,mean_error,share_over_1,pareto\n";
    for (const LodRow& r : rows)
        out << '"' << r.model << "\"," << r.size.width << ',' << r.size.height << ',' << r.bound_px << ',' << r.triangles
            << ',' << r.full_triangles << ',' << r.simplify_ms << ',' << r.frame_ms << ',' << r.frame_lo_ms << ','
            << r.frame_hi_ms << ',' << r.max_error << ',' << r.mean_error << ',' << r.share_over_1 << ','
            << (r.pareto ? 1 : 0) << '\n';
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string lod_markdown(const std::vector<LodRow>& rows, const std::vector<std::string>& skipped) {
    std::ostringstream md;
    md << "\n## Level of detail (`--lod-error PX`)\n\n"
          "Each model in full and simplified for PX pixels of geometric deviation (docs/performance.md#level-of-detail); "
          "errors against the full mesh's frame in 8-bit steps: the largest channel difference, the mean over every "
          "channel of every pixel, and the share of pixels with a channel off by more than 1. Frame time: median "
          "(range) over the timed frames, taken round-robin over the rows. * marks the Pareto front of "
          "(frame time, mean error).\n\n"
          "| model | size | PX | triangles kept | simplify | frame ms (range) | max | mean | > 1 LSB | front |\n"
          "|---|---|---:|---:|---:|---:|---:|---:|---:|:-:|\n";
    char line[512];
    for (const LodRow& r : rows) {
        std::snprintf(line, sizeof line, "| %s | %ux%u | %s | %llu (%.1f %%) | %s | %.2f (%.2f-%.2f) | %d | %.4f | %.3f %% | %s |\n",
                      r.model.c_str(), r.size.width, r.size.height,
                      r.bound_px == 0.0 ? "full" : (std::to_string(r.bound_px).substr(0, 4)).c_str(),
                      static_cast<unsigned long long>(r.triangles),
                      r.full_triangles ? 100.0 * double(r.triangles) / double(r.full_triangles) : 0.0,
                      r.bound_px == 0.0 ? "-" : (std::to_string(int(std::lround(r.simplify_ms))) + " ms").c_str(),
                      r.frame_ms, r.frame_lo_ms, r.frame_hi_ms, r.max_error, r.mean_error, 100.0 * r.share_over_1,
                      r.pareto ? "*" : "");
        md << line;
    }
    for (const std::string& s : skipped) md << "\nSkipped: " << s << "\n";
    return md.str();
}

PlotOutcome write_lod_plot(const std::filesystem::path& dir, const std::vector<LodRow>& rows) {
    std::vector<std::string> models;
    for (const LodRow& r : rows)
        if (std::find(models.begin(), models.end(), r.model) == models.end()) models.push_back(r.model);
    if (models.empty()) return {false, "no level-of-detail rows: lod.png not drawn"};
    {
        // One data block per model (points), then one per model (its front, by frame time).
        std::ofstream dat(dir / "lod-plot.dat");
        for (const std::string& m : models) {
            dat << "# " << m << "\n";
            for (const LodRow& r : rows)
                if (r.model == m)
                    dat << r.frame_ms << ' ' << std::max(r.mean_error, 1e-4) << ' '
                        << (r.bound_px == 0.0 ? std::string("full") : std::to_string(r.bound_px).substr(0, 4)) << "\n";
            dat << "\n\n";
        }
        for (const std::string& m : models) {
            std::vector<const LodRow*> front;
            for (const LodRow& r : rows)
                if (r.model == m && r.pareto) front.push_back(&r);
            std::sort(front.begin(), front.end(), [](const LodRow* a, const LodRow* b) { return a->frame_ms < b->frame_ms; });
            dat << "# front of " << m << "\n";
            for (const LodRow* r : front) dat << r->frame_ms << ' ' << std::max(r->mean_error, 1e-4) << "\n";
            dat << "\n\n";
        }
        std::ofstream gp(dir / "lod.gp");
        gp << "# Generated by `lambert bench accuracy`; run in this folder: gnuplot lod.gp\n"
              "set terminal pngcairo size " << 520 * models.size() << ",420 font ',9'\n"
              "set output 'lod.png'\n"
              "set multiplot layout 1," << models.size() << " title 'level of detail: error against the full mesh vs frame time'\n"
              "set logscale y\nset grid\nset xlabel 'frame ms'\nset ylabel 'mean |difference|, 8-bit steps (0 at 1e-4)'\n";
        for (std::size_t i = 0; i < models.size(); ++i) {
            std::string title;
            for (char c : models[i]) title += c == '\'' ? std::string("''") : std::string(1, c);
            gp << "set title '" << title << "'\n"
               << "plot 'lod-plot.dat' index " << i << " using 1:2 with points pt 7 ps 1.2 lc rgb '#1f77b4' notitle, "
               << "'' index " << i << " using 1:2:3 with labels offset 1.2,0.6 notitle, "
               << "'' index " << models.size() + i << " using 1:2 with lines dt 2 lc rgb '#555555' title 'Pareto front'\n";
        }
        gp << "unset multiplot\n";
        if (!dat || !gp) throw std::runtime_error("cannot write the plot files in " + dir.string());
    }
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
        return {false, "gnuplot not found: lod.png skipped (install gnuplot-nox, then run `gnuplot lod.gp` in " + dir.string() + ")"};
    std::filesystem::remove(dir / "lod.png");
    std::string quoted = "'";
    for (char c : dir.string()) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    const std::string cmd = "cd " + quoted + "' && gnuplot lod.gp";
    if (std::system(cmd.c_str()) != 0 || !std::filesystem::exists(dir / "lod.png")) {
        std::error_code ec;
        std::filesystem::remove(dir / "lod.png", ec);
        return {false, "gnuplot failed: lod.png skipped (script " + (dir / "lod.gp").string() + ")"};
    }
    return {true, "wrote " + (dir / "lod.png").string()};
}

}  // namespace lambert::bench
