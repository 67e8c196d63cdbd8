// The configurations `lambert bench accuracy` renders: sphere tessellation, where the formula
// is evaluated (per fragment or per vertex), how normals are transformed, and MSAA; on the
// textured floor, the texture filter.
//
// The grid is reduced where a full cross product would only repeat itself: tessellation is
// swept for per-fragment (d) at 1x and 4x and per-vertex (d) at 1x; the other normal methods,
// and per-vertex at 4x, are run at one mid tessellation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bench/accuracy_texture.hpp"
#include "render/variant.hpp"

namespace lambert::bench {

struct Config {
    uint32_t segments = 128;  // UV sphere segments; rings = segments / 2
    Variant variant = Variant::Full;  // carries the normal method and the shading
    uint32_t samples = 1;     // MSAA samples: 1 or 4
    Filter filter = Filter::None;  // the textured floor's filter (then segments is 0); None elsewhere

    uint32_t rings() const { return segments / 2; }
    // "fragment" or "vertex".
    const char* shading() const;
    // "a", "b", "c" or "d" (see method_name).
    const char* method() const;
    // Unique key, e.g. "frag-d-s128-4x"; on the textured floor "tex-" and the filter's key.
    std::string id() const;
    // The curve it belongs to in the plot, e.g. "frag-d-4x" (all but the tessellation); a
    // filter's id on the textured floor (one point each).
    std::string family() const;
};

// "(a) mat3(model)", "(b) float inverseTranspose, CPU", "(c) transpose(inverse()) in the shader",
// "(d) lambert normal matrix".
const char* method_name(const std::string& method);

// The full grid, or with `quick` a handful of configurations at low tessellation (for tests).
// Every normal method, both shadings and both sample counts appear in either. Without
// `normal_methods` (the specular scenes) only the tessellation sweep of per-fragment and
// per-vertex shading at 1x, in the same order, is left.
std::vector<Config> config_grid(bool quick, bool normal_methods = true);

// The textured floor's configurations: one per filter, per-fragment (d) at 1x, in Filter order
// (the anisotropic ones where `anisotropy`, the device's samplerAnisotropy).
std::vector<Config> filter_grid(bool anisotropy);

}  // namespace lambert::bench
