// The contract between the C++ side and the shaders. Included by GLSL (shaders/*.vert, *.frag)
// and by C++ (src/render/gpu_interface.hpp, src/render/shader_features.cpp), so the two cannot
// drift apart silently. Plain #defines only: valid in both languages.
#ifndef LAMBERT_INTERFACE_GLSL
#define LAMBERT_INTERFACE_GLSL

// Descriptor set 0: the per-frame uniforms, the lights and the materials.
#define LAMBERT_FRAME_BINDING 0      // uniform Frame (std140)
#define LAMBERT_LIGHTS_BINDING 1     // readonly buffer Lights { vec4 light[]; } (std430), per frame
#define LAMBERT_MATERIALS_BINDING 2  // readonly buffer Materials { vec4 material[]; } (std430)
#define LAMBERT_MAX_LIGHTS 256
// Descriptor set 1 (TEXTURE == 1 only): the draw's base colour texture, an _SRGB image with its
// sampler, bound per draw (a draw without a texture binds a white one).
#define LAMBERT_TEXTURE_SET 1
#define LAMBERT_BASE_TEXTURE_BINDING 0
// Sets 2, 3, ... (TEXTURE == 1 with EMISSION_MAP, SPECULAR_MAP, AMBIENT_MAP): the draw's other
// maps, one set each (the same layout as set 1: one combined image sampler at binding 0), in
// this order and only for the maps a module reads, so that the sets stay contiguous. A draw
// without such a map binds the white texture there (the term's colour, untextured).
#define LAMBERT_MAP_SET_FIRST 2

// Per-draw push constants (std430 offsets in bytes). The normal matrix comes last so that the
// pipelines that do not need it push, and declare, only the bytes before it.
#define LAMBERT_PC_MODEL_OFFSET 0     // mat4: camera-relative model matrix
#define LAMBERT_PC_COLOR_OFFSET 64    // vec4: the lecture's colour (MATERIALS == 0; a unused)
#define LAMBERT_PC_MATERIAL_OFFSET 64 // uint: index of the draw's record in Materials (MATERIALS == 1)
#define LAMBERT_PC_NORMAL_OFFSET 80   // mat3, columns padded to vec4: normal matrix
#define LAMBERT_PC_SIZE_NO_NORMAL 80
#define LAMBERT_PC_SIZE_INDEX_NO_NORMAL 68
#define LAMBERT_PC_SIZE_FULL 128

// Vertex input locations and bindings (one stream per attribute).
#define LAMBERT_ATTR_POSITION 0
#define LAMBERT_ATTR_NORMAL 1
#define LAMBERT_ATTR_COLOR 2     // VERTEX_COLOR == 1: linear RGB per vertex
#define LAMBERT_ATTR_UV 3        // TEXTURE == 1: texture coordinates per vertex

// ---- module defines: what changes a shader's interface is compiled in (CMakeLists.txt) ----
// LIGHTING: where the normal comes from.
#define LAMBERT_LIGHTING_AMBIENT 0  // no term needs a normal: no normal attribute, no normal matrix
#define LAMBERT_LIGHTING_RIGID 1    // normals by mat3(model): exact for rigid/uniform transforms
#define LAMBERT_LIGHTING_FULL 2     // normals by the pushed normal matrix
#define LAMBERT_LIGHTING_SHADER_INVERSE 3  // normals by transpose(inverse(mat3(model))) per vertex
                                           // (a comparison variant for `lambert bench accuracy`)
// SHADING: where the formula is evaluated (default: per fragment).
#define LAMBERT_SHADING_FRAGMENT 0  // per fragment, from the interpolated, renormalized normal
#define LAMBERT_SHADING_VERTEX 1    // per vertex (Gouraud): the vertex stage shades, colours are interpolated
// NORMAL_OUT 1 (only in a run that writes normal channels, `render --normal-channels`): the
// fragment stage also writes the unit world-space normal its lighting used (facing the viewer on
// a back face, as the lighting flips it) to a second colour attachment, LAMBERT_NORMAL_ATTACHMENT:
// R32G32B32A32_UINT holding the float bits of x, y, z (an integer format, so that an MSAA resolve
// keeps sample 0 instead of averaging unit vectors). Per vertex (Gouraud) the vertex stage passes
// its unit vertex normal on (LAMBERT_VARYING_SHADING_NORMAL), written interpolated and
// renormalized. Modules without it have no second output, varying or instruction for it.
#define LAMBERT_NORMAL_ATTACHMENT 1
#define LAMBERT_VARYING_SHADING_NORMAL 6
// WORLD_POS 1: the fragment stage receives the camera-relative position (point and spot lights,
// or specular with a local viewer, shaded per fragment). MATERIALS 1: the draw's material is a
// record of the Materials buffer; 0: the pushed colour is ambient and diffuse, nothing else.
// VERTEX_COLOR 1: a colour stream multiplies the material's ambient and diffuse colours (per
// fragment: passed on as a varying at LAMBERT_VARYING_COLOR; per vertex: applied where it shades).
#define LAMBERT_VARYING_COLOR 2
// TEXTURE 1: a base colour texture, read at the interpolated texture coordinates
// (LAMBERT_VARYING_UV) in the fragment stage, multiplies the ambient and diffuse colours. Per
// vertex (Gouraud), the vertex stage shades the ambient and diffuse part and the rest (specular,
// emission) apart, each clamped as GL clamps colours, and the fragment stage adds texel * the
// first to the second (GL's separate specular colour).
#define LAMBERT_VARYING_UV 3
#define LAMBERT_VARYING_REST_FRONT 4
#define LAMBERT_VARYING_REST_BACK 5
// EMISSION_MAP 1 (with TEXTURE 1 and MATERIALS 1): an emission texture multiplies the emission
// colour. SPECULAR_MAP 1: a specular texture multiplies the specular colour. AMBIENT_MAP 1: an
// ambient texture multiplies the ambient colour of the draws whose ambient colour does not follow
// the base colour texture (an OBJ map_Ka of its own). Per fragment each is read in the fragment
// stage before the model is evaluated. Per vertex (Gouraud) the vertex stage shades the specular
// part and the own-ambient part apart (each clamped, LAMBERT_VARYING_SPECULAR_*, _AMBIENT_*), the
// fragment stage multiplies each by its texel and adds it; the emission colour, which does not
// vary over a draw, is passed flat (LAMBERT_VARYING_EMISSION) and multiplied by its texel there,
// unclamped, as per fragment.
#define LAMBERT_VARYING_SPECULAR_FRONT 7
#define LAMBERT_VARYING_SPECULAR_BACK 8
#define LAMBERT_VARYING_AMBIENT_FRONT 9
#define LAMBERT_VARYING_AMBIENT_BACK 10
#define LAMBERT_VARYING_EMISSION 11

// ---- specialization constants: the terms and light kinds a scene uses ----
// Set when the pipeline is built (render/shader_features.cpp); a term switched off is folded
// away by the driver's compiler, so it costs no instruction. Counts are per light kind; the
// Lights buffer holds the directional records first, then the point, then the spot records.
#define LAMBERT_SC_DIRECTIONAL 0   // uint: number of directional lights
#define LAMBERT_SC_POINT 1         // uint: number of point lights
#define LAMBERT_SC_SPOT 2          // uint: number of spot lights
#define LAMBERT_SC_AMBIENT 3       // bool: ambient_mat * scene ambient
#define LAMBERT_SC_LIGHT_AMBIENT 4 // bool: ambient_mat * each light's ambient
#define LAMBERT_SC_DIFFUSE 5       // bool
#define LAMBERT_SC_SPECULAR 6      // bool
#define LAMBERT_SC_EMISSION 7      // bool
#define LAMBERT_SC_ATTENUATION 8   // bool: some point/spot light has attenuation other than [1, 0, 0]
#define LAMBERT_SC_RANGE 9         // bool: some point/spot light has a finite range (glTF window)
#define LAMBERT_SC_SMOOTH_CONE 10  // bool: some spot light has glTF's smooth cone edge
#define LAMBERT_SC_PHONG 11        // bool: r.v instead of Blinn's n.h
#define LAMBERT_SC_LOCAL_VIEWER 12 // bool: v = normalize(eye - P) instead of the camera's backward axis
// Light records, in vec4 units: [0] direction towards the light (directional) or position
// (point, spot; camera-relative); then, when present, ambient, diffuse, specular (rgb);
// attenuation (k0, k1, k2, 1/range); spot (axis xyz, cos cutoff) and spot2 (exponent, smooth
// scale, smooth offset, unused). Offsets are the same for every kind that has the field.
#define LAMBERT_SC_DIR_STRIDE 13
#define LAMBERT_SC_POINT_STRIDE 14
#define LAMBERT_SC_SPOT_STRIDE 15
#define LAMBERT_SC_POINT_BASE 16   // first point record
#define LAMBERT_SC_SPOT_BASE 17    // first spot record
#define LAMBERT_SC_L_AMBIENT 18
#define LAMBERT_SC_L_DIFFUSE 19
#define LAMBERT_SC_L_SPECULAR 20
#define LAMBERT_SC_L_ATTENUATION 21
#define LAMBERT_SC_L_SPOT 22       // spot2 follows at L_SPOT + 1
// Material records, in vec4 units: ambient, diffuse, specular (rgb, shininess in w), emission,
// each only when a term reads it; ambient shares diffuse's slot when every material has both equal.
#define LAMBERT_SC_MAT_STRIDE 23
#define LAMBERT_SC_MAT_AMBIENT 24
#define LAMBERT_SC_MAT_DIFFUSE 25
#define LAMBERT_SC_MAT_SPECULAR 26
#define LAMBERT_SC_MAT_EMISSION 27
// bool, of the target rather than the scene: per-vertex (Gouraud) colours clamped to [0, 1] as
// GL clamps vertex colours (8-bit targets); off for float targets, which keep unclamped values.
#define LAMBERT_SC_CLAMP_VERTEX_COLOR 28
#define LAMBERT_SC_COUNT 29

#endif
