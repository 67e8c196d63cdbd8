// What the glTF importer checks and reads in a file's raw bytes before tinygltf parses them:
// the GLB container, the JSON nesting depth, and the uris of texture images (which are never
// opened). No tinygltf types here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <set>
#include <string>

namespace lambert {

// The little-endian 32-bit word at `at` (at + 4 <= b.size()).
uint32_t read_u32(const std::string& b, std::size_t at);

// Throws InputError("<file>: ...") unless `b` is a GLB 2.0 container whose header length is the
// file's size, whose first chunk is a non-empty JSON chunk and whose chunks all lie inside it
// (stricter than tinygltf, which ignores the 8-byte BIN chunk header in its bounds check).
void check_glb(const std::string& b, const std::string& file);

// Throws InputError when the JSON text nests arrays/objects deeper than 256 levels: tinygltf
// converts `extras` and `extensions` recursively, so a file of nested brackets would overflow
// the stack.
void check_json_depth(const char* json, std::size_t size, const std::string& file);

// tinygltf's decoding of a uri before it looks the file up ('+' is a space, %XX a byte).
std::string uri_decode(const std::string& uri);

// The external uris (decoded) of `images` that no buffer shares. A best effort: a uri this
// misses is read like a buffer, still confined and within the budget.
std::set<std::string> image_only_uris(const char* json, std::size_t size);

}  // namespace lambert
