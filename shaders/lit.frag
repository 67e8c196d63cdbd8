#version 450
#extension GL_GOOGLE_include_directive : require
// Fragment stage: the lecture's model, color*ambient + color*diffuse*max(dot(L, N), 0).
// LIGHTING == LAMBERT_LIGHTING_AMBIENT compiles to color*ambient with no normal input;
// SHADING == LAMBERT_SHADING_VERTEX (Gouraud) only interpolates the colours the vertex stage made.
#include "interface.glsl"
#include "lighting.glsl"

#if SHADING == LAMBERT_SHADING_VERTEX
// Gouraud: the vertex stage evaluated the formula for both sides of the surface.
layout(location = 0) in vec3 in_front_color;
layout(location = 1) in vec3 in_back_color;
#else
layout(push_constant, std430) uniform Draw {
    layout(offset = LAMBERT_PC_COLOR_OFFSET) vec4 color;
} draw;
#if LIGHTING != LAMBERT_LIGHTING_AMBIENT
layout(location = 0) in vec3 in_normal;
#endif
#endif
layout(location = 0) out vec4 out_color;

void main() {
#if SHADING == LAMBERT_SHADING_VERTEX
    vec3 c = gl_FrontFacing ? in_front_color : in_back_color;
#elif LIGHTING == LAMBERT_LIGHTING_AMBIENT
    vec3 c = draw.color.rgb * frame.ambient.rgb;
#else
    // Renormalize after interpolation; a back face (seen only on double-sided surfaces, the
    // others are culled) is lit as the surface it is, so its normal faces the viewer.
    vec3 n = safe_normalize(in_normal);
    vec3 c = lambert_shade(draw.color.rgb, gl_FrontFacing ? n : -n);
#endif
    out_color = vec4(c, 1.0);
}
