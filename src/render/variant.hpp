// Pipeline variants: the normal source and where the model is evaluated, the two choices that
// shape the vertex stage. Each scene gets the cheapest one that renders it exactly, so a feature
// the scene does not use costs nothing (no attribute, no push-constant byte, no ALU); the terms
// and light kinds are chosen next to it (render/shader_features.hpp).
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
    // Comparison variants for `lambert bench accuracy`: choose_variant() never returns them,
    // they are used only when forced.
    FloatInverse,   // full's shaders, but the pushed matrix is inverseTranspose(mat3(model)) computed
                    // on the CPU in float (normal-matrix method (b)), 128 bytes
    ShaderInverse,  // transpose(inverse(mat3(model))) per vertex in the shader (method (c)), 80 bytes
    Gouraud,        // full's normals, the formula per vertex and the colour interpolated, 128 bytes
};

// Every variant, in enum order.
inline constexpr Variant kAllVariants[] = {Variant::Ambient,      Variant::Rigid,         Variant::Full,
                                           Variant::FloatInverse, Variant::ShaderInverse, Variant::Gouraud};

// Which normal matrix fills DrawConstants::normal_matrix (pushed only when push_constant_bytes
// is LAMBERT_PC_SIZE_FULL).
enum class NormalMatrixSource {
    Lambert,               // lambert::normal_matrix(): double cofactor, scaled, sign of det
    FloatInverseTranspose  // glm::inverseTranspose of the float 3x3 the GPU receives
};

struct VariantInfo {
    const char* name;
    int vertex_lighting;          // the LIGHTING define of its vertex module (shaders/interface.glsl)
    int fragment_lighting;        // ... and of its fragment module
    bool per_vertex;              // SHADING == LAMBERT_SHADING_VERTEX
    bool normals;                 // the normal attribute is read
    bool normal_matrix;           // the normal matrix is pushed (LAMBERT_PC_NORMAL_OFFSET)
    NormalMatrixSource normal_source = NormalMatrixSource::Lambert;
};

const VariantInfo& info(Variant v);
// "ambient", "rigid", "full", and the comparison variants "float_inverse", "shader_inverse", "gouraud".
std::optional<Variant> parse_variant(std::string_view name);

struct VariantChoice {
    Variant variant;
    std::string reason;  // one line for --explain
};

VariantChoice choose_variant(const DrawList& draws);

}  // namespace lambert
