#version 450
// Deliberately broken for tests/test_check_shaders.cpp, checked with `--as diffuse_frag`: a Frame
// block that disagrees with lambert's FrameUniforms. viewer_axis (line 7) is at offset 64 where
// C++ has 80, and ambient (line 8) is a vec3 (12 bytes, not 16) at offset 80 (not 64).
layout(set = 0, binding = 0, std140) uniform Frame {
    mat4 view_proj;
    vec4 viewer_axis;
    vec3 ambient;
} frame;

layout(location = 0) out vec4 out_color;

void main() { out_color = vec4(frame.ambient + frame.viewer_axis.xyz, 1.0); }
