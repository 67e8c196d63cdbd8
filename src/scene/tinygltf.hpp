// tinygltf's declarations, included the one way lambert includes them. Debian ships tinygltf as
// a compiled library (libtinygltf, built with stb_image), so only the header is needed; its
// warnings are not lambert's.
#pragma once

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wpedantic"
#include <tiny_gltf.h>
#pragma GCC diagnostic pop
