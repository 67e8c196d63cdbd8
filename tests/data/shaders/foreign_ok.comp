#version 450
// A valid shader that is not one of lambert's (tests/test_check_shaders.cpp): compiled once
// with no defines; its 128-byte push-constant block is exactly at Vulkan's guaranteed limit.
layout(local_size_x = 64) in;

layout(push_constant, std430) uniform Params {
    mat4 a;
    mat4 b;
} params;

layout(set = 0, binding = 0, std430) buffer Out { vec4 values[]; } result;

void main() { result.values[gl_GlobalInvocationID.x] = params.a * params.b[0]; }
