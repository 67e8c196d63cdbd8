#version 450
#extension GL_GOOGLE_include_directive : require
// Vertex stage of every lambert pipeline. LIGHTING (see interface.glsl) picks what it reads:
// the ambient variant has no normal input and no normal matrix at all.
#include "interface.glsl"
#include "lighting.glsl"

layout(location = LAMBERT_ATTR_POSITION) in vec3 in_position;

layout(push_constant, std430) uniform Draw {
    layout(offset = LAMBERT_PC_MODEL_OFFSET) mat4 model;  // camera-relative
#if LIGHTING == LAMBERT_LIGHTING_FULL
    layout(offset = LAMBERT_PC_NORMAL_OFFSET) mat3 normal_matrix;
#endif
} draw;

#if LIGHTING != LAMBERT_LIGHTING_AMBIENT
layout(location = LAMBERT_ATTR_NORMAL) in vec3 in_normal;
layout(location = 0) out vec3 out_normal;  // world space, not normalized
#endif

void main() {
    gl_Position = frame.view_proj * (draw.model * vec4(in_position, 1.0));
#if LIGHTING == LAMBERT_LIGHTING_FULL
    out_normal = draw.normal_matrix * in_normal;
#elif LIGHTING == LAMBERT_LIGHTING_RIGID
    out_normal = mat3(draw.model) * in_normal;
#endif
}
