#version 450
#extension GL_GOOGLE_include_directive : require
// Vertex stage of every lambert pipeline. LIGHTING (see interface.glsl) picks what it reads:
// the ambient variant has no normal input and no normal matrix at all. SHADING ==
// LAMBERT_SHADING_VERTEX evaluates the formula here (Gouraud) instead of passing the normal on.
#include "interface.glsl"
#include "lighting.glsl"

layout(location = LAMBERT_ATTR_POSITION) in vec3 in_position;

layout(push_constant, std430) uniform Draw {
    layout(offset = LAMBERT_PC_MODEL_OFFSET) mat4 model;  // camera-relative
#if SHADING == LAMBERT_SHADING_VERTEX
    layout(offset = LAMBERT_PC_COLOR_OFFSET) vec4 color;
#endif
#if LIGHTING == LAMBERT_LIGHTING_FULL
    layout(offset = LAMBERT_PC_NORMAL_OFFSET) mat3 normal_matrix;
#endif
} draw;

#if LIGHTING != LAMBERT_LIGHTING_AMBIENT
layout(location = LAMBERT_ATTR_NORMAL) in vec3 in_normal;
#if SHADING == LAMBERT_SHADING_VERTEX
// Gouraud: the formula for both sides; the fragment stage picks by gl_FrontFacing.
layout(location = 0) out vec3 out_front_color;
layout(location = 1) out vec3 out_back_color;
#else
layout(location = 0) out vec3 out_normal;  // world space, not normalized
#endif
#endif

void main() {
    gl_Position = frame.view_proj * (draw.model * vec4(in_position, 1.0));
#if LIGHTING != LAMBERT_LIGHTING_AMBIENT
#if LIGHTING == LAMBERT_LIGHTING_FULL
    vec3 n = draw.normal_matrix * in_normal;
#elif LIGHTING == LAMBERT_LIGHTING_SHADER_INVERSE
    vec3 n = transpose(inverse(mat3(draw.model))) * in_normal;
#else
    vec3 n = mat3(draw.model) * in_normal;
#endif
#if SHADING == LAMBERT_SHADING_VERTEX
    lambert_shade_both_sides(draw.color.rgb, safe_normalize(n), out_front_color, out_back_color);
#else
    out_normal = n;
#endif
#endif
}
