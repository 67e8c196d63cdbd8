// The implementations of tinygltf and tinyobjloader, compiled from the same Debian headers as
// the libtinygltf/libtinyobjloader libraries the normal build links, but here with the fuzzing
// instrumentation (coverage feedback, ASan, UBSan), so libFuzzer can steer into them and the
// sanitizers see their memory accesses. Configuration as in the normal build: tinyobjloader with
// TINYOBJLOADER_USE_DOUBLE (Debian's CMake target); tinygltf without stb_image, which lambert
// never calls (it installs its own image loader that ignores images; the macros are set for the
// whole fuzz build so every file sees the same TinyGLTF class).
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>

#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
