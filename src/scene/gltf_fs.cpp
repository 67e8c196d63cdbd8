#include "scene/gltf_fs.hpp"

#include <optional>

#include "scene/input_error.hpp"
#include "scene/model_import.hpp"

namespace lambert {

const std::string kGltfBaseMark = "\x01model-folder";

namespace {

// The uri tinygltf asked for, or nullopt for a lookup outside the model's folder.
std::optional<std::string> reference_of(const std::string& path) {
    if (path.size() <= kGltfBaseMark.size() + 1 || path.compare(0, kGltfBaseMark.size(), kGltfBaseMark) != 0 ||
        path[kGltfBaseMark.size()] != '/')
        return std::nullopt;
    return path.substr(kGltfBaseMark.size() + 1);
}

bool fs_exists(const std::string& path, void* user) {
    const auto* ctx = static_cast<const GltfFsContext*>(user);
    const std::optional<std::string> ref = reference_of(path);
    return ref && !ctx->image_only.count(*ref);  // existence is settled when it is opened
}
std::string fs_expand(const std::string& path, void*) { return path; }  // no shell-style expansion
bool fs_read(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    auto* ctx = static_cast<GltfFsContext*>(user);
    const std::optional<std::string> ref = reference_of(path);
    try {
        if (!ref) throw InputError(ctx->gltf.name + ": a buffer is looked up outside the model's folder");
        const InputFile& f = ctx->files.open_reference(ctx->gltf, *ref, "buffer uri", kMaxGltfBytes);
        // A file read once can still be handed to tinygltf for many buffers, each a copy: the
        // copies count against the input's budget too.
        ctx->delivered += f.bytes->size();
        if (ctx->delivered > ctx->files.limits().max_bytes)
            throw InputError(ctx->gltf.name + ": buffer uri '" + quote_input(*ref) + "': the file's buffers hold more than " +
                             std::to_string(ctx->files.limits().max_bytes) + " bytes in all (--max-input-bytes)");
        out->assign(f.bytes->begin(), f.bytes->end());
        return true;
    } catch (const InputError& e) {
        if (ctx->refusal.empty()) ctx->refusal = e.what();
        if (err) *err += std::string(e.what()) + "\n";
        return false;
    }
}
bool fs_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "writing is disabled\n";
    return false;
}

}  // namespace

tinygltf::FsCallbacks gltf_fs_callbacks(GltfFsContext& ctx) {
    return tinygltf::FsCallbacks{&fs_exists, &fs_expand, &fs_read, &fs_write, &ctx};
}

}  // namespace lambert
