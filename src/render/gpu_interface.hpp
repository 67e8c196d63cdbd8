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
    glm::mat4 view_proj;  // projection * view rotation; positions arrive camera-relative
    glm::vec4 ambient;
    glm::vec4 light_dir[LAMBERT_MAX_LIGHTS];      // unit, towards the light, world space
    glm::vec4 light_diffuse[LAMBERT_MAX_LIGHTS];
    uint32_t light_count;
    uint32_t pad_[3];
};
static_assert(offsetof(FrameUniforms, ambient) == 64);
static_assert(offsetof(FrameUniforms, light_dir) == 80);
static_assert(offsetof(FrameUniforms, light_diffuse) == 80 + 16 * LAMBERT_MAX_LIGHTS);
static_assert(offsetof(FrameUniforms, light_count) == 80 + 32 * LAMBERT_MAX_LIGHTS);
static_assert(sizeof(FrameUniforms) == 80 + 32 * LAMBERT_MAX_LIGHTS + 16);

// Push-constant block `Draw` (std430). Variants without a normal matrix push only the first
// LAMBERT_PC_SIZE_NO_NORMAL bytes.
struct DrawConstants {
    glm::mat4 model;             // camera-relative model matrix, T(-eye) * M, rounded to float last
    glm::vec4 color;             // rgb; a = 1
    glm::vec4 normal_matrix[3];  // columns of the mat3, each padded to vec4 (std430)
};
static_assert(offsetof(DrawConstants, model) == LAMBERT_PC_MODEL_OFFSET);
static_assert(offsetof(DrawConstants, color) == LAMBERT_PC_COLOR_OFFSET);
static_assert(offsetof(DrawConstants, normal_matrix) == LAMBERT_PC_NORMAL_OFFSET);
static_assert(sizeof(DrawConstants) == LAMBERT_PC_SIZE_FULL);
static_assert(LAMBERT_PC_SIZE_FULL <= 128, "Vulkan guarantees only 128 bytes of push constants");

}  // namespace lambert
