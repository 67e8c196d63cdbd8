// Pipeline variants: each scene gets the cheapest shader pair that renders it exactly, so a
// feature the scene does not use costs nothing (no attribute, no push-constant byte, no ALU).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "scene/draw_list.hpp"

namespace lambert {

enum class Variant {
    Ambient,  // no diffuse light: positions only, color*ambient, 80-byte push constants
    Rigid,    // every transform rigid or uniformly scaled: normals by mat3(model), 80 bytes
    Full,     // some transform general or singular: normals by the pushed normal matrix, 128 bytes
};

struct VariantInfo {
    const char* name;
    const char* vertex_shader;    // embedded SPIR-V names (CMakeLists.txt VARIANTS)
    const char* fragment_shader;
    bool normals;                 // the normal attribute is read
    uint32_t push_constant_bytes;
};

const VariantInfo& info(Variant v);
std::optional<Variant> parse_variant(std::string_view name);  // "ambient", "rigid", "full"

struct VariantChoice {
    Variant variant;
    std::string reason;  // one line for --explain
};

VariantChoice choose_variant(const DrawList& draws);

}  // namespace lambert
