// Shared GLSL: the frame uniforms, the light and material buffers, and the classic lighting
// model (docs/lighting.md). Every term is behind a specialization constant (interface.glsl):
// a scene pays only for the terms and light kinds it uses.
#ifndef LAMBERT_LIGHTING_GLSL
#define LAMBERT_LIGHTING_GLSL

#ifndef NORMAL_OUT
#define NORMAL_OUT 0
#endif
#ifndef SHADING
#define SHADING LAMBERT_SHADING_FRAGMENT
#endif
#ifndef WORLD_POS
#define WORLD_POS 0
#endif
#ifndef MATERIALS
#define MATERIALS 0
#endif
#ifndef VERTEX_COLOR
#define VERTEX_COLOR 0
#endif
#ifndef TEXTURE
#define TEXTURE 0
#endif
#ifndef EMISSION_MAP
#define EMISSION_MAP 0
#endif
#ifndef SPECULAR_MAP
#define SPECULAR_MAP 0
#endif
#ifndef AMBIENT_MAP
#define AMBIENT_MAP 0
#endif
// The sets of the other maps, numbered on from LAMBERT_MAP_SET_FIRST over the maps the module
// reads (render/shader_features.cpp's map_sets says the same for the pipeline layout).
#define LAMBERT_EMISSION_SET LAMBERT_MAP_SET_FIRST
#define LAMBERT_SPECULAR_SET (LAMBERT_MAP_SET_FIRST + EMISSION_MAP)
#define LAMBERT_AMBIENT_SET (LAMBERT_MAP_SET_FIRST + EMISSION_MAP + SPECULAR_MAP)

layout(set = 0, binding = LAMBERT_FRAME_BINDING, std140) uniform Frame {
    mat4 view_proj;    // projection * view rotation (camera-relative)
    vec4 ambient;      // rgb: the scene's ambient
    vec4 viewer_axis;  // xyz: the camera's backward axis, world space (the infinite viewer's v)
} frame;

layout(set = 0, binding = LAMBERT_LIGHTS_BINDING, std430) readonly buffer Lights {
    vec4 light[];
} lights;

#if MATERIALS == 1
layout(set = 0, binding = LAMBERT_MATERIALS_BINDING, std430) readonly buffer Materials {
    vec4 material[];
} materials;
#endif

layout(constant_id = LAMBERT_SC_DIRECTIONAL) const uint N_DIRECTIONAL = 0u;
layout(constant_id = LAMBERT_SC_POINT) const uint N_POINT = 0u;
layout(constant_id = LAMBERT_SC_SPOT) const uint N_SPOT = 0u;
layout(constant_id = LAMBERT_SC_AMBIENT) const bool TERM_AMBIENT = true;
layout(constant_id = LAMBERT_SC_LIGHT_AMBIENT) const bool TERM_LIGHT_AMBIENT = false;
layout(constant_id = LAMBERT_SC_DIFFUSE) const bool TERM_DIFFUSE = true;
layout(constant_id = LAMBERT_SC_SPECULAR) const bool TERM_SPECULAR = false;
layout(constant_id = LAMBERT_SC_EMISSION) const bool TERM_EMISSION = false;
layout(constant_id = LAMBERT_SC_ATTENUATION) const bool ATTENUATION = false;
layout(constant_id = LAMBERT_SC_RANGE) const bool RANGE = false;
layout(constant_id = LAMBERT_SC_SMOOTH_CONE) const bool SMOOTH_CONE = false;
layout(constant_id = LAMBERT_SC_PHONG) const bool PHONG = false;
layout(constant_id = LAMBERT_SC_LOCAL_VIEWER) const bool LOCAL_VIEWER = true;
layout(constant_id = LAMBERT_SC_DIR_STRIDE) const uint DIR_STRIDE = 2u;
layout(constant_id = LAMBERT_SC_POINT_STRIDE) const uint POINT_STRIDE = 2u;
layout(constant_id = LAMBERT_SC_SPOT_STRIDE) const uint SPOT_STRIDE = 4u;
layout(constant_id = LAMBERT_SC_POINT_BASE) const uint POINT_BASE = 0u;
layout(constant_id = LAMBERT_SC_SPOT_BASE) const uint SPOT_BASE = 0u;
layout(constant_id = LAMBERT_SC_L_AMBIENT) const uint L_AMBIENT = 0u;
layout(constant_id = LAMBERT_SC_L_DIFFUSE) const uint L_DIFFUSE = 1u;
layout(constant_id = LAMBERT_SC_L_SPECULAR) const uint L_SPECULAR = 0u;
layout(constant_id = LAMBERT_SC_L_ATTENUATION) const uint L_ATTENUATION = 0u;
layout(constant_id = LAMBERT_SC_L_SPOT) const uint L_SPOT = 2u;
layout(constant_id = LAMBERT_SC_MAT_STRIDE) const uint MAT_STRIDE = 1u;
layout(constant_id = LAMBERT_SC_MAT_AMBIENT) const uint MAT_AMBIENT = 0u;
layout(constant_id = LAMBERT_SC_MAT_DIFFUSE) const uint MAT_DIFFUSE = 0u;
layout(constant_id = LAMBERT_SC_MAT_SPECULAR) const uint MAT_SPECULAR = 0u;
layout(constant_id = LAMBERT_SC_MAT_EMISSION) const uint MAT_EMISSION = 0u;

// Unit vector along v, or the zero vector when v has no usable direction (zero, denormal-small,
// infinite or NaN length): a surface without a normal gets no diffuse or specular light, never NaN.
vec3 safe_normalize(vec3 v) {
    float len2 = dot(v, v);
    if (!(len2 > 1e-30) || isinf(len2)) return vec3(0.0);
    return v * inversesqrt(len2);
}

// x^e with GL's pow(0, 0) = 1 (GLSL's pow is undefined at x <= 0).
float pow_gl(float x, float e) {
    if (e == 0.0) return 1.0;
    return x > 0.0 ? pow(x, e) : 0.0;
}

struct SurfaceMaterial {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float shininess;
    vec3 emission;
    bool ambient_textured;  // TEXTURE == 1: the base colour texture multiplies the ambient colour too
};

// The lecture's single colour: ambient = diffuse = c.
SurfaceMaterial colour_material(vec3 c) {
    return SurfaceMaterial(c, c, vec3(0.0), 0.0, vec3(0.0), true);
}

// The surface's own colour `c` (a vertex colour) times the material's ambient and diffuse colours.
SurfaceMaterial tinted(SurfaceMaterial m, vec3 c) {
    m.ambient *= c;
    m.diffuse *= c;
    return m;
}

// The colours the base colour texture multiplies: the diffuse one, and the ambient one unless the
// material keeps it untextured (an OBJ Ka of its own).
SurfaceMaterial texture_tinted(SurfaceMaterial m, vec3 t) {
    if (m.ambient_textured) m.ambient *= t;
    m.diffuse *= t;
    return m;
}

// The part of the material the base colour texture multiplies alone, and the rest alone (Gouraud
// with a texture). The rest leaves out what a map of its own multiplies (specular_part,
// own_ambient_part, and the emission, which the fragment stage adds).
SurfaceMaterial textured_part(SurfaceMaterial m) {
    return SurfaceMaterial(m.ambient_textured ? m.ambient : vec3(0.0), m.diffuse, vec3(0.0), m.shininess, vec3(0.0), true);
}
SurfaceMaterial untextured_part(SurfaceMaterial m) {
    vec3 ambient = m.ambient_textured || AMBIENT_MAP == 1 ? vec3(0.0) : m.ambient;
    vec3 specular = SPECULAR_MAP == 1 ? vec3(0.0) : m.specular;
    vec3 emission = EMISSION_MAP == 1 ? vec3(0.0) : m.emission;
    return SurfaceMaterial(ambient, vec3(0.0), specular, m.shininess, emission, true);
}
SurfaceMaterial specular_part(SurfaceMaterial m) {
    return SurfaceMaterial(vec3(0.0), vec3(0.0), m.specular, m.shininess, vec3(0.0), true);
}
SurfaceMaterial own_ambient_part(SurfaceMaterial m) {
    return SurfaceMaterial(m.ambient_textured ? vec3(0.0) : m.ambient, vec3(0.0), vec3(0.0), m.shininess, vec3(0.0), true);
}

#if MATERIALS == 1
// Record `index` of the Materials buffer; only the fields a live term reads are fetched.
SurfaceMaterial buffer_material(uint index) {
    SurfaceMaterial m = SurfaceMaterial(vec3(0.0), vec3(0.0), vec3(0.0), 0.0, vec3(0.0), true);
    uint base = index * MAT_STRIDE;
#if TEXTURE == 1
    // w of the ambient colour's slot: 1 where the texture multiplies it (pack_materials).
    if (TERM_AMBIENT || TERM_LIGHT_AMBIENT) {
        vec4 a = materials.material[base + MAT_AMBIENT];
        m.ambient = a.rgb;
        m.ambient_textured = a.w > 0.5;
    }
#else
    if (TERM_AMBIENT || TERM_LIGHT_AMBIENT) m.ambient = materials.material[base + MAT_AMBIENT].rgb;
#endif
    if (TERM_DIFFUSE) m.diffuse = materials.material[base + MAT_DIFFUSE].rgb;
    if (TERM_SPECULAR) {
        vec4 s = materials.material[base + MAT_SPECULAR];
        m.specular = s.rgb;
        m.shininess = s.w;
    }
    if (TERM_EMISSION) m.emission = materials.material[base + MAT_EMISSION].rgb;
    return m;
}
#endif

// S of the model: Blinn-Phong max(n.h, 0)^shininess or Phong max(r.v, 0)^shininess. Blinn-Phong
// is 0 when |L + v| <= 1e-6 (L and v opposite to within 1e-6 rad): the half vector has no
// direction there, and two float unit vectors that should cancel leave ~1e-7 of rounding noise.
float specular_power(vec3 n, vec3 l, vec3 v, float n_dot_l, float shininess) {
    if (PHONG) return pow_gl(max(dot(2.0 * n_dot_l * n - l, v), 0.0), shininess);
    vec3 h = l + v;
    float len2 = dot(h, h);
    if (!(len2 > 1e-12)) return 0.0;
    return pow_gl(max(dot(n, h * inversesqrt(len2)), 0.0), shininess);
}

// One light's bracket: ambient_mat*ambient_i + max(n.L, 0)*diffuse_mat*diffuse_i + f*S*specular_mat*specular_i.
vec3 light_terms(SurfaceMaterial m, uint rec, vec3 l, vec3 n, vec3 v) {
    vec3 c = vec3(0.0);
    float n_dot_l = dot(l, n);
    if (TERM_LIGHT_AMBIENT) c += m.ambient * lights.light[rec + L_AMBIENT].rgb;
    if (TERM_DIFFUSE) c += m.diffuse * lights.light[rec + L_DIFFUSE].rgb * max(n_dot_l, 0.0);
    if (TERM_SPECULAR && n_dot_l > 0.0)
        c += m.specular * lights.light[rec + L_SPECULAR].rgb * specular_power(n, l, v, n_dot_l, m.shininess);
    return c;
}

// Direction and distance to a positioned light from p (camera-relative). Scaled by the largest
// component first so that a light 1e20 away neither overflows nor loses its direction.
void towards(vec3 light_pos, vec3 p, out vec3 l, out float d) {
    vec3 t = light_pos - p;
    float big = max(max(abs(t.x), abs(t.y)), abs(t.z));
    if (!(big > 0.0) || isinf(big)) {
        l = vec3(0.0);
        d = big;
        return;
    }
    vec3 s = t / big;
    float len = length(s);
    l = s / len;
    d = big * len;
}

// att * spot of a positioned light; att is kept finite (so that 0 * att is 0).
float light_factor(uint rec, vec3 l, float d, bool spot) {
    float f = 1.0;
    if (ATTENUATION || RANGE) {
        vec4 k = lights.light[rec + L_ATTENUATION];
        if (ATTENUATION) {
            float q = k.x + k.y * d + k.z * d * d;
            f = q > 2.95e-39 ? 1.0 / q : 3.4e38;
        }
        if (RANGE) {
            float r = d * k.w;
            float r2 = r * r;
            f *= clamp(1.0 - r2 * r2, 0.0, 1.0);
        }
    }
    if (spot) {
        vec4 s = lights.light[rec + L_SPOT];
        vec4 s2 = lights.light[rec + L_SPOT + 1u];
        float t = dot(-l, s.xyz);
        float cone = t >= s.w ? pow_gl(max(t, 0.0), s2.x) : 0.0;
        if (SMOOTH_CONE) {
            float e = clamp(t * s2.y + s2.z, 0.0, 1.0);
            cone *= e * e;
        }
        f *= cone;
    }
    return f;
}

// att * spot * the bracket of the point or spot light at record `rec`, or 0 where it does not reach.
vec3 positioned_light(SurfaceMaterial m, uint rec, vec3 p, vec3 n, vec3 v, bool spot) {
    vec3 l;
    float d;
    towards(lights.light[rec].xyz, p, l, d);
    float f = light_factor(rec, l, d, spot);
    return f > 0.0 ? f * light_terms(m, rec, l, n, v) : vec3(0.0);
}

// The whole model at camera-relative position p with unit (or zero) world-space normal n.
vec3 lambert_shade(SurfaceMaterial m, vec3 p, vec3 n) {
    vec3 v = LOCAL_VIEWER ? safe_normalize(-p) : frame.viewer_axis.xyz;
    vec3 c = vec3(0.0);
    if (TERM_EMISSION) c = m.emission;
    if (TERM_AMBIENT) c += m.ambient * frame.ambient.rgb;
    for (uint i = 0u; i < N_DIRECTIONAL; ++i) {
        uint rec = i * DIR_STRIDE;
        c += light_terms(m, rec, lights.light[rec].xyz, n, v);
    }
    // Positioned lights need the position: a fragment stage without it has no code for them
    // (their counts are 0 there), which also keeps its pipeline quick to build.
#if WORLD_POS == 1 || SHADING == LAMBERT_SHADING_VERTEX
    for (uint i = 0u; i < N_POINT; ++i) {
        uint rec = POINT_BASE + i * POINT_STRIDE;
        c += positioned_light(m, rec, p, n, v, false);
    }
    for (uint i = 0u; i < N_SPOT; ++i) c += positioned_light(m, SPOT_BASE + i * SPOT_STRIDE, p, n, v, true);
#endif
    return c;
}

#endif
