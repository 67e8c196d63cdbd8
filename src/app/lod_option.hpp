// --lod-error PX (render, render --frames, view): level of detail as an opt-in. Absent or 0 (the
// default), meshes are drawn exactly as loaded and nothing of scene/mesh_lod.hpp runs; a
// positive PX simplifies each drawn mesh once, before upload, to at most PX pixels of
// geometric deviation as scene/mesh_lod.hpp defines it (docs/performance.md#level-of-detail).
#pragma once

#include <cstdio>
#include <vector>

#include "scene/mesh_lod.hpp"

namespace CLI { class App; }

namespace lambert {

// The largest --lod-error accepted, in pixels.
inline constexpr double kMaxLodError = 10000.0;

// Registers --lod-error on `cmd`; a word that is no finite number in 0 .. kMaxLodError is
// refused by CLI11 with app/number_option.hpp's message (exit 2).
void add_lod_option(CLI::App& cmd, double& px);

// With px > 0: simplifies `scene` for `view` and returns its meshes' counts; with px == 0: does
// nothing and returns no entry.
std::vector<LodMesh> apply_lod_option(Scene& scene, double px, const LodView& view);

// --explain's lines for the meshes that apply_lod_option simplified (nothing when it returned none).
void print_lod(std::FILE* out, double px, const std::vector<LodMesh>& meshes);

}  // namespace lambert
