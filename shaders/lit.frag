#version 450
#extension GL_GOOGLE_include_directive : require
// Fragment stage: the classic model per fragment (lighting.glsl), or, with SHADING ==
// LAMBERT_SHADING_VERTEX (Gouraud), only the colours the vertex stage made. LIGHTING ==
// LAMBERT_LIGHTING_AMBIENT has no normal input; WORLD_POS, MATERIALS, VERTEX_COLOR and TEXTURE
// as in lit.vert: with TEXTURE the base colour texture is read here, in both shadings, and with
// EMISSION_MAP, SPECULAR_MAP and AMBIENT_MAP the other maps (interface.glsl).
#include "interface.glsl"
#include "lighting.glsl"

#if TEXTURE == 1
layout(set = LAMBERT_TEXTURE_SET, binding = LAMBERT_BASE_TEXTURE_BINDING) uniform sampler2D base_texture;
layout(location = LAMBERT_VARYING_UV) in vec2 in_uv;
#endif
#if EMISSION_MAP == 1
layout(set = LAMBERT_EMISSION_SET, binding = 0) uniform sampler2D emission_texture;
#endif
#if SPECULAR_MAP == 1
layout(set = LAMBERT_SPECULAR_SET, binding = 0) uniform sampler2D specular_texture;
#endif
#if AMBIENT_MAP == 1
layout(set = LAMBERT_AMBIENT_SET, binding = 0) uniform sampler2D ambient_texture;
#endif
#if SHADING == LAMBERT_SHADING_VERTEX
layout(location = 0) in vec3 in_front_color;
layout(location = 1) in vec3 in_back_color;
#if TEXTURE == 1
layout(location = LAMBERT_VARYING_REST_FRONT) in vec3 in_front_rest;
layout(location = LAMBERT_VARYING_REST_BACK) in vec3 in_back_rest;
#endif
#if SPECULAR_MAP == 1
layout(location = LAMBERT_VARYING_SPECULAR_FRONT) in vec3 in_front_specular;
layout(location = LAMBERT_VARYING_SPECULAR_BACK) in vec3 in_back_specular;
#endif
#if AMBIENT_MAP == 1
layout(location = LAMBERT_VARYING_AMBIENT_FRONT) in vec3 in_front_ambient;
layout(location = LAMBERT_VARYING_AMBIENT_BACK) in vec3 in_back_ambient;
#endif
#if EMISSION_MAP == 1
layout(location = LAMBERT_VARYING_EMISSION) flat in vec3 in_emission;
#endif
#else
layout(push_constant, std430) uniform Draw {
#if MATERIALS == 1
    layout(offset = LAMBERT_PC_MATERIAL_OFFSET) uint material;
#else
    layout(offset = LAMBERT_PC_COLOR_OFFSET) vec4 color;
#endif
} draw;
#if LIGHTING != LAMBERT_LIGHTING_AMBIENT
layout(location = 0) in vec3 in_normal;
#endif
#if WORLD_POS == 1
layout(location = 1) in vec3 in_position;
#endif
#if VERTEX_COLOR == 1
layout(location = LAMBERT_VARYING_COLOR) in vec3 in_color;
#endif
#endif
layout(location = 0) out vec4 out_color;
#if NORMAL_OUT == 1
#if SHADING == LAMBERT_SHADING_VERTEX
layout(location = LAMBERT_VARYING_SHADING_NORMAL) in vec3 in_shading_normal;
#endif
layout(location = LAMBERT_NORMAL_ATTACHMENT) out uvec4 out_normal;  // float bits of the unit normal
#endif

void main() {
#if SHADING == LAMBERT_SHADING_VERTEX
    vec3 c = gl_FrontFacing ? in_front_color : in_back_color;
#if TEXTURE == 1
    c = c * texture(base_texture, in_uv).rgb + (gl_FrontFacing ? in_front_rest : in_back_rest);
#endif
#if SPECULAR_MAP == 1
    c += (gl_FrontFacing ? in_front_specular : in_back_specular) * texture(specular_texture, in_uv).rgb;
#endif
#if AMBIENT_MAP == 1
    c += (gl_FrontFacing ? in_front_ambient : in_back_ambient) * texture(ambient_texture, in_uv).rgb;
#endif
#if EMISSION_MAP == 1
    c += in_emission * texture(emission_texture, in_uv).rgb;
#endif
#if NORMAL_OUT == 1
    // The vertex normals the vertex stage shaded with, interpolated; the back colour was shaded
    // with the flipped one.
    vec3 n = safe_normalize(in_shading_normal);
    n = gl_FrontFacing ? n : -n;
#endif
#else
#if MATERIALS == 1
    SurfaceMaterial m = buffer_material(draw.material);
#else
    SurfaceMaterial m = colour_material(draw.color.rgb);
#endif
#if VERTEX_COLOR == 1
    m = tinted(m, in_color);
#endif
#if TEXTURE == 1
    m = texture_tinted(m, texture(base_texture, in_uv).rgb);
#endif
#if EMISSION_MAP == 1
    m.emission *= texture(emission_texture, in_uv).rgb;
#endif
#if SPECULAR_MAP == 1
    m.specular *= texture(specular_texture, in_uv).rgb;
#endif
#if AMBIENT_MAP == 1
    if (!m.ambient_textured) m.ambient *= texture(ambient_texture, in_uv).rgb;
#endif
#if LIGHTING != LAMBERT_LIGHTING_AMBIENT
    // Renormalize after interpolation; a back face (seen only on double-sided surfaces, the
    // others are culled) is lit as the surface it is, so its normal faces the viewer.
    vec3 n = safe_normalize(in_normal);
    n = gl_FrontFacing ? n : -n;
#else
    vec3 n = vec3(0.0);
#endif
#if WORLD_POS == 1
    vec3 p = in_position;
#else
    vec3 p = vec3(0.0);
#endif
    vec3 c = lambert_shade(m, p, n);
#endif
    out_color = vec4(c, 1.0);
#if NORMAL_OUT == 1
    out_normal = uvec4(floatBitsToUint(n), 0u);
#endif
}
