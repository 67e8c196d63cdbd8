#include "scene/gltf_prescan.hpp"

#include <cstring>
#include <string_view>

#include <nlohmann/json.hpp>

#include "scene/input_error.hpp"

namespace lambert {

uint32_t read_u32(const std::string& b, std::size_t at) {
    uint32_t v;
    std::memcpy(&v, b.data() + at, 4);  // GLB is little-endian, like every target of this project
    return v;
}

// The GLB container, checked more strictly than tinygltf does (it ignores the 8-byte BIN chunk
// header in its bounds check): header, JSON chunk first, every chunk inside the file.
void check_glb(const std::string& b, const std::string& file) {
    if (b.size() < 20) throw InputError(file + ": GLB file is truncated (" + std::to_string(b.size()) + " bytes)");
    const uint32_t version = read_u32(b, 4), length = read_u32(b, 8);
    if (version != 2) throw InputError(file + ": GLB version " + std::to_string(version) + " is not supported (glTF 2.0 only)");
    if (length != b.size())
        throw InputError(file + ": GLB header length is " + std::to_string(length) + " bytes but the file has " +
                         std::to_string(b.size()));
    std::size_t at = 12;
    for (int chunk = 0; at < length; ++chunk) {
        if (length - at < 8) throw InputError(file + ": GLB chunk " + std::to_string(chunk) + " header is truncated");
        const uint32_t size = read_u32(b, at), type = read_u32(b, at + 4);
        if (size > length - at - 8)
            throw InputError(file + ": GLB chunk " + std::to_string(chunk) + " length " + std::to_string(size) +
                             " runs past the end of the file");
        if (chunk == 0 && (type != 0x4E4F534Au || size == 0))
            throw InputError(file + ": GLB first chunk is not a non-empty JSON chunk");
        at += 8 + std::size_t{size};
    }
}

// JSON nested deeper than this is refused before parsing: tinygltf converts `extras` and
// `extensions` recursively, so a hostile file of nested brackets would overflow the stack.
constexpr int kMaxJsonDepth = 256;

void check_json_depth(const char* json, std::size_t size, const std::string& file) {
    int depth = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < size; ++i) {
        const char c = json[i];
        if (in_string) {
            if (c == '\\') ++i;  // skip the escaped character
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonDepth)
                throw InputError(file + ": JSON is nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
}

// tinygltf's decoding of a uri before it looks the file up ('+' is a space, %XX a byte).
std::string uri_decode(const std::string& uri) {
    auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return 0;  // as tinygltf: a bad digit counts as 0
    };
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '+') {
            out += ' ';
        } else if (uri[i] == '%' && i + 2 < uri.size()) {
            out += static_cast<char>((hex(uri[i + 1]) << 4) | hex(uri[i + 2]));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

// The external uris of `images` that no buffer shares, so that the file lookups can skip them.
// Only a best effort: a uri this misses is read like a buffer (confined and within the budget).
std::set<std::string> image_only_uris(const char* json, std::size_t size) {
    std::set<std::string> images, buffers;
    if (std::string_view(json, size).find("\"images\"") == std::string_view::npos) return images;
    const nlohmann::json doc = nlohmann::json::parse(json, json + size, nullptr, /*allow_exceptions=*/false);
    auto collect = [&doc](const char* key, std::set<std::string>& into) {
        if (!doc.is_object() || !doc.contains(key) || !doc[key].is_array()) return;
        for (const auto& item : doc[key])
            if (item.is_object() && item.contains("uri") && item["uri"].is_string())
                into.insert(uri_decode(item["uri"].get<std::string>()));
    };
    collect("images", images);
    collect("buffers", buffers);
    for (const std::string& b : buffers) images.erase(b);
    return images;
}

}  // namespace lambert
