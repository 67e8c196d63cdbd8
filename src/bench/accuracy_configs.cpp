#include "bench/accuracy_configs.hpp"

#include <initializer_list>

namespace lambert::bench {

const char* Config::shading() const { return variant == Variant::Gouraud ? "vertex" : "fragment"; }

const char* Config::method() const {
    switch (variant) {
        case Variant::Rigid: return "a";
        case Variant::FloatInverse: return "b";
        case Variant::ShaderInverse: return "c";
        default: return "d";  // Full and Gouraud: lambert's normal matrix
    }
}

std::string Config::id() const {
    if (filter != Filter::None) return std::string("tex-") + filter_key(filter);
    return std::string(variant == Variant::Gouraud ? "vert" : "frag") + "-" + method() + "-s" + std::to_string(segments) +
           "-" + std::to_string(samples) + "x";
}

std::string Config::family() const {
    if (filter != Filter::None) return id();
    return std::string(variant == Variant::Gouraud ? "vert" : "frag") + "-" + method() + "-" + std::to_string(samples) +
           "x";
}

const char* method_name(const std::string& method) {
    if (method == "a") return "(a) mat3(model)";
    if (method == "b") return "(b) float inverseTranspose, CPU";
    if (method == "c") return "(c) transpose(inverse()) in the shader";
    return "(d) lambert normal matrix";
}

std::vector<Config> config_grid(bool quick, bool normal_methods) {
    const std::initializer_list<uint32_t> sweep = {8, 16, 32, 64, 128, 256, 512, 1024};
    const std::initializer_list<uint32_t> quick_sweep = {16, 64};
    const uint32_t mid = quick ? 64 : 128;
    std::vector<Config> grid;
    for (uint32_t s : quick ? quick_sweep : sweep) {
        grid.push_back({s, Variant::Full, 1});
        if (normal_methods) grid.push_back({s, Variant::Full, 4});
        grid.push_back({s, Variant::Gouraud, 1});
    }
    if (!normal_methods) return grid;
    grid.push_back({mid, Variant::Gouraud, 4});
    for (Variant v : {Variant::Rigid, Variant::FloatInverse, Variant::ShaderInverse}) grid.push_back({mid, v, 1});
    return grid;
}

std::vector<Config> filter_grid(bool anisotropy) {
    std::vector<Config> grid;
    for (Filter f : {Filter::Nearest, Filter::Linear, Filter::Bilinear, Filter::Trilinear, Filter::Aniso2, Filter::Aniso16})
        if (anisotropy || (f != Filter::Aniso2 && f != Filter::Aniso16)) grid.push_back({0, Variant::Full, 1, f});
    return grid;
}

}  // namespace lambert::bench
