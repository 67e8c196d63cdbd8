#version 450
// Deliberately broken for tests/test_check_shaders.cpp: a type error on line 6.
layout(location = 0) out vec4 out_color;

void main() {
    float x = vec3(1.0, 2.0, 3.0);
    out_color = vec4(x);
}
