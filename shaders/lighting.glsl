// Shared GLSL: the frame uniforms and the lecture's lighting model.
#ifndef LAMBERT_LIGHTING_GLSL
#define LAMBERT_LIGHTING_GLSL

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

// color*ambient + sum of color*diffuse*max(dot(L, N), 0), with N unit (or zero) in world space.
vec3 lambert_shade(vec3 color, vec3 n) {
    vec3 result = color * frame.ambient.rgb;
    for (uint i = 0u; i < frame.light_count; ++i)
        result += color * frame.light_diffuse[i].rgb * max(dot(frame.light_dir[i].xyz, n), 0.0);
    return result;
}

#endif
