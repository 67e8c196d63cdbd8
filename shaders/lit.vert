#version 450
#extension GL_GOOGLE_include_directive : require
// Vertex stage of every lambert pipeline. The module defines (interface.glsl) pick its interface:
// LIGHTING the normal source (none at all for LAMBERT_LIGHTING_AMBIENT), SHADING == VERTEX
// evaluates the model here (Gouraud), WORLD_POS passes the camera-relative position on,
// MATERIALS says where the Gouraud stage finds the material, VERTEX_COLOR reads the colour
// stream (applied here when Gouraud, passed on otherwise) and TEXTURE the texture coordinates
// (passed on; Gouraud then shades the textured and the untextured part apart, and, with
// SPECULAR_MAP and AMBIENT_MAP, the specular and own-ambient parts too; EMISSION_MAP passes the
// emission colour on flat).
#include "interface.glsl"
#include "lighting.glsl"

layout(location = LAMBERT_ATTR_POSITION) in vec3 in_position;

layout(push_constant, std430) uniform Draw {
    layout(offset = LAMBERT_PC_MODEL_OFFSET) mat4 model;  // camera-relative
#if SHADING == LAMBERT_SHADING_VERTEX
#if MATERIALS == 1
    layout(offset = LAMBERT_PC_MATERIAL_OFFSET) uint material;
#else
    layout(offset = LAMBERT_PC_COLOR_OFFSET) vec4 color;
#endif
#endif
#if LIGHTING == LAMBERT_LIGHTING_FULL
    layout(offset = LAMBERT_PC_NORMAL_OFFSET) mat3 normal_matrix;
#endif
} draw;

#if LIGHTING != LAMBERT_LIGHTING_AMBIENT
layout(location = LAMBERT_ATTR_NORMAL) in vec3 in_normal;
#endif
#if VERTEX_COLOR == 1
layout(location = LAMBERT_ATTR_COLOR) in vec3 in_color;
#endif
#if TEXTURE == 1
layout(location = LAMBERT_ATTR_UV) in vec2 in_uv;
layout(location = LAMBERT_VARYING_UV) out vec2 out_uv;
#endif
#if SHADING == LAMBERT_SHADING_VERTEX
// Gouraud: the model for both sides, each clamped to [0, 1] as GL clamps vertex colours (an
// 8-bit target; a float target keeps the values unclamped); the fragment stage picks by
// gl_FrontFacing.
layout(constant_id = LAMBERT_SC_CLAMP_VERTEX_COLOR) const bool CLAMP_VERTEX_COLOR = true;
vec3 vertex_color(vec3 c) { return CLAMP_VERTEX_COLOR ? clamp(c, 0.0, 1.0) : c; }
layout(location = 0) out vec3 out_front_color;
layout(location = 1) out vec3 out_back_color;
#if TEXTURE == 1
layout(location = LAMBERT_VARYING_REST_FRONT) out vec3 out_front_rest;
layout(location = LAMBERT_VARYING_REST_BACK) out vec3 out_back_rest;
#endif
#if SPECULAR_MAP == 1
layout(location = LAMBERT_VARYING_SPECULAR_FRONT) out vec3 out_front_specular;
layout(location = LAMBERT_VARYING_SPECULAR_BACK) out vec3 out_back_specular;
#endif
#if AMBIENT_MAP == 1
layout(location = LAMBERT_VARYING_AMBIENT_FRONT) out vec3 out_front_ambient;
layout(location = LAMBERT_VARYING_AMBIENT_BACK) out vec3 out_back_ambient;
#endif
#if EMISSION_MAP == 1
layout(location = LAMBERT_VARYING_EMISSION) flat out vec3 out_emission;
#endif
#if NORMAL_OUT == 1
layout(location = LAMBERT_VARYING_SHADING_NORMAL) out vec3 out_shading_normal;  // unit, world space
#endif
#else
#if LIGHTING != LAMBERT_LIGHTING_AMBIENT
layout(location = 0) out vec3 out_normal;  // world space, not normalized
#endif
#if WORLD_POS == 1
layout(location = 1) out vec3 out_position;  // camera-relative world position
#endif
#if VERTEX_COLOR == 1
layout(location = LAMBERT_VARYING_COLOR) out vec3 out_color;
#endif
#endif

void main() {
    vec4 p = draw.model * vec4(in_position, 1.0);
    gl_Position = frame.view_proj * p;
#if LIGHTING == LAMBERT_LIGHTING_FULL
    vec3 n = draw.normal_matrix * in_normal;
#elif LIGHTING == LAMBERT_LIGHTING_SHADER_INVERSE
    vec3 n = transpose(inverse(mat3(draw.model))) * in_normal;
#elif LIGHTING == LAMBERT_LIGHTING_RIGID
    vec3 n = mat3(draw.model) * in_normal;
#else
    vec3 n = vec3(0.0);
#endif
#if SHADING == LAMBERT_SHADING_VERTEX
#if MATERIALS == 1
    SurfaceMaterial m = buffer_material(draw.material);
#else
    SurfaceMaterial m = colour_material(draw.color.rgb);
#endif
#if VERTEX_COLOR == 1
    m = tinted(m, in_color);
#endif
    vec3 un = safe_normalize(n);
#if TEXTURE == 1
    SurfaceMaterial textured = textured_part(m), rest = untextured_part(m);
    out_front_color = vertex_color(lambert_shade(textured, p.xyz, un));
    out_back_color = vertex_color(lambert_shade(textured, p.xyz, -un));
    out_front_rest = vertex_color(lambert_shade(rest, p.xyz, un));
    out_back_rest = vertex_color(lambert_shade(rest, p.xyz, -un));
#if SPECULAR_MAP == 1
    SurfaceMaterial specular = specular_part(m);
    out_front_specular = vertex_color(lambert_shade(specular, p.xyz, un));
    out_back_specular = vertex_color(lambert_shade(specular, p.xyz, -un));
#endif
#if AMBIENT_MAP == 1
    SurfaceMaterial own_ambient = own_ambient_part(m);
    out_front_ambient = vertex_color(lambert_shade(own_ambient, p.xyz, un));
    out_back_ambient = vertex_color(lambert_shade(own_ambient, p.xyz, -un));
#endif
#if EMISSION_MAP == 1
    out_emission = m.emission;  // 0 where TERM_EMISSION is off (buffer_material)
#endif
#else
    out_front_color = vertex_color(lambert_shade(m, p.xyz, un));
    out_back_color = vertex_color(lambert_shade(m, p.xyz, -un));
#endif
#if NORMAL_OUT == 1
    out_shading_normal = un;
#endif
#else
#if LIGHTING != LAMBERT_LIGHTING_AMBIENT
    out_normal = n;
#endif
#if WORLD_POS == 1
    out_position = p.xyz;
#endif
#if VERTEX_COLOR == 1
    out_color = in_color;
#endif
#endif
#if TEXTURE == 1
    out_uv = in_uv;
#endif
}
