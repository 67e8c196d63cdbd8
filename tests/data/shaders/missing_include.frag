#version 450
#extension GL_GOOGLE_include_directive : require
// Deliberately broken for tests/test_check_shaders.cpp: includes a file that does not exist next
// to it (line 5); the message names the path that was tried.
#include "no_such_header.glsl"

layout(location = 0) out vec4 out_color;

void main() { out_color = vec4(1.0); }
