// C++ mirrors of the GPU-visible structs in shaders/lighting.glsl and shaders/lit.*, pinned to the
// numbers in shaders/interface.glsl by static_assert.
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "../../shaders/interface.glsl"

namespace lambert {

// Uniform block `Frame` (std140, set 0, binding LAMBERT_FRAME_BINDING).
struct FrameUniforms {
    glm::mat4 view_proj;    // projection * view rotation; positions arrive camera-relative
    glm::vec4 ambient;      // rgb: the scene's ambient
    glm::vec4 viewer_axis;  // xyz: the camera's backward axis (the infinite viewer's v)
};
static_assert(offsetof(FrameUniforms, ambient) == 64);
static_assert(offsetof(FrameUniforms, viewer_axis) == 80);
static_assert(sizeof(FrameUniforms) == 96);

// The Lights and Materials storage buffers are arrays of vec4 records whose layout the
// specialization constants describe (render/shader_features.hpp, shaders/interface.glsl).

// Push-constant block `Draw` (std430). Pipelines without a normal matrix push only the bytes
// before it (push_constant_bytes() in render/shader_features.hpp).
struct DrawConstants {
    glm::mat4 model;             // camera-relative model matrix, T(-eye) * M, rounded to float last
    glm::vec4 color;             // MATERIALS == 0: rgb, a = 1. MATERIALS == 1: the first 4 bytes
                                 // are the uint32 index `material` (LAMBERT_PC_MATERIAL_OFFSET)
    glm::vec4 normal_matrix[3];  // columns of the mat3, each padded to vec4 (std430)
};
static_assert(offsetof(DrawConstants, model) == LAMBERT_PC_MODEL_OFFSET);
static_assert(offsetof(DrawConstants, color) == LAMBERT_PC_COLOR_OFFSET);
static_assert(LAMBERT_PC_MATERIAL_OFFSET == LAMBERT_PC_COLOR_OFFSET);
static_assert(LAMBERT_PC_SIZE_INDEX_NO_NORMAL == LAMBERT_PC_MATERIAL_OFFSET + 4);
static_assert(offsetof(DrawConstants, normal_matrix) == LAMBERT_PC_NORMAL_OFFSET);
static_assert(sizeof(DrawConstants) == LAMBERT_PC_SIZE_FULL);
static_assert(LAMBERT_PC_SIZE_FULL <= 128, "Vulkan guarantees only 128 bytes of push constants");

}  // namespace lambert
