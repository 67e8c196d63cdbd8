#version 450
#extension GL_GOOGLE_include_directive : require
// Fragment stage: the lecture's model, color*ambient + color*diffuse*max(dot(L, N), 0).
// LIGHTING == LAMBERT_LIGHTING_AMBIENT compiles to color*ambient with no normal input.
#include "interface.glsl"
#include "lighting.glsl"

layout(push_constant, std430) uniform Draw {
    layout(offset = LAMBERT_PC_COLOR_OFFSET) vec4 color;
} draw;

#if LIGHTING != LAMBERT_LIGHTING_AMBIENT
layout(location = 0) in vec3 in_normal;
#endif
layout(location = 0) out vec4 out_color;

void main() {
#if LIGHTING == LAMBERT_LIGHTING_AMBIENT
    vec3 c = draw.color.rgb * frame.ambient.rgb;
#else
    // Renormalize after interpolation; a back face (seen only on double-sided surfaces, the
    // others are culled) is lit as the surface it is, so its normal faces the viewer.
    vec3 n = safe_normalize(in_normal);
    vec3 c = lambert_shade(draw.color.rgb, gl_FrontFacing ? n : -n);
#endif
    out_color = vec4(c, 1.0);
}
