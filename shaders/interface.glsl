// The contract between the C++ side and the shaders. Included by GLSL (shaders/*.vert, *.frag)
// and by C++ (src/render/gpu_interface.hpp, which static_asserts its structs against these
// numbers), so the two cannot drift apart silently. Plain #defines only: valid in both languages.
#ifndef LAMBERT_INTERFACE_GLSL
#define LAMBERT_INTERFACE_GLSL

// Per-frame uniform buffer (std140), set 0.
#define LAMBERT_FRAME_BINDING 0
#define LAMBERT_MAX_LIGHTS 256

// Per-draw push constants (std430 offsets in bytes). The normal matrix comes last so that the
// variants that do not need it push, and declare, only the first LAMBERT_PC_SIZE_NO_NORMAL bytes.
#define LAMBERT_PC_MODEL_OFFSET 0    // mat4: camera-relative model matrix
#define LAMBERT_PC_COLOR_OFFSET 64   // vec4: material colour (rgb; a unused)
#define LAMBERT_PC_NORMAL_OFFSET 80  // mat3, columns padded to vec4: normal matrix
#define LAMBERT_PC_SIZE_NO_NORMAL 80
#define LAMBERT_PC_SIZE_FULL 128

// Vertex input locations and bindings (one stream per attribute).
#define LAMBERT_ATTR_POSITION 0
#define LAMBERT_ATTR_NORMAL 1

// LIGHTING variant values (the shaders are compiled once per value, see CMakeLists.txt).
#define LAMBERT_LIGHTING_AMBIENT 0  // no lights: no normal attribute, no normal matrix
#define LAMBERT_LIGHTING_RIGID 1    // normals by mat3(model): exact for rigid/uniform transforms
#define LAMBERT_LIGHTING_FULL 2     // normals by the pushed normal matrix
#define LAMBERT_LIGHTING_SHADER_INVERSE 3  // normals by transpose(inverse(mat3(model))) per vertex
                                           // (a comparison variant for `lambert bench accuracy`)

// SHADING variant values: where the formula is evaluated (default: per fragment).
#define LAMBERT_SHADING_FRAGMENT 0  // per fragment, from the interpolated, renormalized normal
#define LAMBERT_SHADING_VERTEX 1    // per vertex (Gouraud): the vertex stage shades, colours are interpolated

#endif
