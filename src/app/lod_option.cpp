#include "app/lod_option.hpp"

#include <CLI/CLI.hpp>

#include "app/number_option.hpp"
#include "scene/input_error.hpp"

namespace lambert {

void add_lod_option(CLI::App& cmd, double& px) {
    cmd.add_option("--lod-error", px,
                   "Level of detail: simplify each mesh once to about PX pixels of geometric deviation from the "
                   "scene's camera (docs/performance.md#level-of-detail); 0 (the default): exact, no simplification")
        ->check(number_in(0.0, kMaxLodError));
}

std::vector<LodMesh> apply_lod_option(Scene& scene, double px, const LodView& view) {
    if (px == 0.0) return {};
    return simplify_for_lod(scene, px, view);
}

void print_lod(std::FILE* out, double px, const std::vector<LodMesh>& meshes) {
    if (meshes.empty()) return;
    uint64_t before = 0, after = 0, drawn_before = 0, drawn_after = 0;
    for (const LodMesh& m : meshes) {
        before += m.triangles_before;
        after += m.triangles_after;
        drawn_before += m.draws * m.triangles_before;
        drawn_after += m.draws * m.triangles_after;
    }
    std::fprintf(out, "level of detail (--lod-error %g px): %llu of %llu triangles kept in %zu meshes, %llu of %llu drawn\n",
                 px, static_cast<unsigned long long>(after), static_cast<unsigned long long>(before), meshes.size(),
                 static_cast<unsigned long long>(drawn_after), static_cast<unsigned long long>(drawn_before));
    constexpr std::size_t kListed = 32;  // a file of many meshes gets a line per mesh up to here
    for (std::size_t i = 0; i < meshes.size(); ++i) {
        if (i == kListed) {
            std::fprintf(out, "  ... and %zu more meshes\n", meshes.size() - kListed);
            break;
        }
        const LodMesh& m = meshes[i];
        if (!m.drawn) {
            std::fprintf(out, "  mesh %zu '%s': %llu triangles, not drawn (kept)\n", i, quote_input(m.name).c_str(),
                         static_cast<unsigned long long>(m.triangles_before));
            continue;
        }
        std::fprintf(out, "  mesh %zu '%s' (%u draws): %llu -> %llu triangles; error allowed %.3g, meshoptimizer's "
                          "estimate %.3g (model units)\n",
                     i, quote_input(m.name).c_str(), m.draws, static_cast<unsigned long long>(m.triangles_before),
                     static_cast<unsigned long long>(m.triangles_after), m.allowed_error, m.estimated_error);
    }
}

}  // namespace lambert
