#version 450
#extension GL_GOOGLE_include_directive : require
// Deliberately broken for tests/test_check_shaders.cpp: shaders/lit.vert with the normal matrix
// at offset 64 (line 13) where lambert's DrawConstants has it at 80. Valid GLSL and valid
// SPIR-V: only the layout check against the C++ side (`--as full_vert`) can catch it.
#include "../../../shaders/interface.glsl"
#include "../../../shaders/lighting.glsl"

layout(location = LAMBERT_ATTR_POSITION) in vec3 in_position;

layout(push_constant, std430) uniform Draw {
    layout(offset = LAMBERT_PC_MODEL_OFFSET) mat4 model;
    layout(offset = 64) mat3 normal_matrix;
} draw;

layout(location = LAMBERT_ATTR_NORMAL) in vec3 in_normal;
layout(location = 0) out vec3 out_normal;

void main() {
    gl_Position = frame.view_proj * (draw.model * vec4(in_position, 1.0));
    out_normal = draw.normal_matrix * in_normal;
}
