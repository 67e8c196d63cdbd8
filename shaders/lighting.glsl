// Shared GLSL: the frame uniforms and the lecture's lighting model.
#ifndef LAMBERT_LIGHTING_GLSL
#define LAMBERT_LIGHTING_GLSL

// Where the formula is evaluated: per fragment unless the variant defines SHADING (interface.glsl).
#ifndef SHADING
#define SHADING LAMBERT_SHADING_FRAGMENT
#endif

layout(set = 0, binding = LAMBERT_FRAME_BINDING, std140) uniform Frame {
    mat4 view_proj;                          // projection * view rotation (camera-relative)
    vec4 ambient;                            // rgb
    vec4 light_dir[LAMBERT_MAX_LIGHTS];      // xyz: unit vector towards the light, world space
    vec4 light_diffuse[LAMBERT_MAX_LIGHTS];  // rgb
    uint light_count;
} frame;

// Unit vector along v, or the zero vector when v has no usable direction (zero, denormal-small,
// infinite or NaN length): a surface without a normal gets ambient light only, never NaN.
vec3 safe_normalize(vec3 v) {
    float len2 = dot(v, v);
    if (!(len2 > 1e-30) || isinf(len2)) return vec3(0.0);
    return v * inversesqrt(len2);
}

// The scene's light count (== frame.light_count), a specialization constant set when the pipeline
// is built: the loops below then have a constant trip count and are unrolled with constant array
// indices. On lavapipe a loop bounded by the uniform costs ~3x the whole fragment shader.
layout(constant_id = 0) const uint LAMBERT_LIGHT_COUNT = 1u;

// color*ambient + sum of color*diffuse*max(dot(L, N), 0), with N unit (or zero) in world space.
vec3 lambert_shade(vec3 color, vec3 n) {
    vec3 result = color * frame.ambient.rgb;
    for (uint i = 0u; i < LAMBERT_LIGHT_COUNT; ++i)
        result += color * frame.light_diffuse[i].rgb * max(dot(frame.light_dir[i].xyz, n), 0.0);
    return result;
}

// Both sides in one pass, for per-vertex shading: front = lambert_shade(color, n) and
// back = lambert_shade(color, -n), term by term the same arithmetic, sharing the dot products.
void lambert_shade_both_sides(vec3 color, vec3 n, out vec3 front, out vec3 back) {
    front = color * frame.ambient.rgb;
    back = front;
    for (uint i = 0u; i < LAMBERT_LIGHT_COUNT; ++i) {
        float d = dot(frame.light_dir[i].xyz, n);
        vec3 k = color * frame.light_diffuse[i].rgb;
        front += k * max(d, 0.0);
        back += k * max(-d, 0.0);
    }
}

#endif
