#version 450
// Deliberately broken for tests/test_check_shaders.cpp: a 144-byte push-constant block, over the
// 128 bytes Vulkan guarantees. `tail` (line 9) is the member that crosses the limit.
layout(location = 0) in vec3 in_position;

layout(push_constant, std430) uniform Draw {
    mat4 model;
    mat4 view;
    vec4 tail;
} draw;

void main() { gl_Position = draw.view * draw.model * vec4(in_position, 1.0) + draw.tail; }
