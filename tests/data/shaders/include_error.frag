#version 450
#extension GL_GOOGLE_include_directive : require
// Deliberately broken for tests/test_check_shaders.cpp: the error is in the included file,
// include_error.glsl line 5, and must be reported there.
#include "include_error.glsl"

layout(location = 0) out vec4 out_color;

void main() { out_color = vec4(brighten(vec3(0.5)), 1.0); }
