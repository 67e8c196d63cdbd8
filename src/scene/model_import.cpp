#include "scene/model_import.hpp"

#include <algorithm>
#include <cctype>
#include <limits>
#include <utility>

#include "scene/gltf_import.hpp"
#include "scene/input_error.hpp"
#include "scene/limits.hpp"
#include "scene/obj_import.hpp"

namespace lambert {

std::string one_line(std::string s, const char* fallback) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
    // A parser's message may quote the input (tinygltf echoes a malformed data URI whole): only
    // its start is kept, and the work is linear in what is kept.
    const std::size_t total = s.size();
    std::string out;
    for (const char c : std::string_view(s).substr(0, 2 * kMaxQuotedBytes)) {
        if (c == '\n') out += "; ";
        else if (c != '\r') out += c;
    }
    out = quote_input(out, out.size());
    if (total > 2 * kMaxQuotedBytes) out += "... (" + std::to_string(total - 2 * kMaxQuotedBytes) + " more bytes)";
    return out.empty() ? fallback : out;
}

std::string model_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

std::uint64_t max_model_bytes(const std::filesystem::path& path) {
    return model_extension(path) == ".obj" ? kMaxObjBytes : kMaxGltfBytes;
}

void import_model(InputFiles& files, const InputFile& file, const std::filesystem::path& path, ModelStack& stack,
                  Scene& scene, std::optional<Material> material, const ImportOptions& options) {
    const std::string ext = model_extension(path);

    // Import into a scratch scene so that a throw leaves `scene` untouched; the importers keep
    // the stack balanced themselves (RAII frames), checked once more here.
    Scene part;
    part.lighting.lights.clear();
    const std::size_t depth = stack.depth();
    if (ext == ".gltf" || ext == ".glb") {
        import_gltf(files, file, stack, part, material, options.max_draws);
    } else if (ext == ".obj") {
        import_obj(files, file, part, stack.top(), material, options);
    } else {
        throw InputError(file.name + ": unknown model format '" + quote_input(ext) + "' (expected .gltf, .glb or .obj)");
    }
    if (stack.depth() != depth) throw std::logic_error("import_model: importer left the ModelStack unbalanced");
    if (part.draws.empty()) throw InputError(file.name + ": nothing to draw (no triangles)");

    const std::size_t base = scene.meshes.size();
    if (base + part.meshes.size() > std::numeric_limits<uint32_t>::max())
        throw InputError(file.name + ": too many meshes in the scene");
    scene.meshes.reserve(base + part.meshes.size());
    scene.draws.reserve(scene.draws.size() + part.draws.size());
    scene.lighting.lights.reserve(scene.lighting.lights.size() + part.lighting.lights.size());
    const std::size_t cameras = std::min(part.cameras.size(), kMaxFileCameras - std::min(kMaxFileCameras, scene.cameras.size()));
    scene.cameras.reserve(scene.cameras.size() + cameras);
    uint64_t pixels = 0;
    for (const std::vector<TextureImage>* images : {&scene.images, &part.images})
        for (const TextureImage& i : *images) pixels += uint64_t(i.pixels->width) * i.pixels->height;
    if (pixels > kMaxScenePixels)
        throw InputError(file.name + ": the scene's texture images hold more than " + std::to_string(kMaxScenePixels) +
                         " pixels in all");
    const auto image_base = static_cast<uint32_t>(scene.images.size());
    const auto texture_base = static_cast<int32_t>(scene.textures.size());
    scene.images.reserve(scene.images.size() + part.images.size());
    scene.textures.reserve(scene.textures.size() + part.textures.size());
    scene.warnings.reserve(scene.warnings.size() + part.warnings.size());
    for (Texture& t : part.textures) t.image += image_base;
    for (Draw& d : part.draws) {
        d.mesh += static_cast<uint32_t>(base);
        for (int32_t* t : {&d.base_texture, &d.emission_texture, &d.specular_texture, &d.ambient_texture})
            if (*t >= 0) *t += texture_base;
    }
    // Only nothrow moves from here on (after the reserves), so the strong guarantee holds.
    std::move(part.meshes.begin(), part.meshes.end(), std::back_inserter(scene.meshes));
    scene.draws.insert(scene.draws.end(), part.draws.begin(), part.draws.end());
    scene.lighting.lights.insert(scene.lighting.lights.end(), part.lighting.lights.begin(),
                                 part.lighting.lights.end());
    std::move(part.cameras.begin(), part.cameras.begin() + static_cast<std::ptrdiff_t>(cameras),
              std::back_inserter(scene.cameras));
    std::move(part.images.begin(), part.images.end(), std::back_inserter(scene.images));
    scene.textures.insert(scene.textures.end(), part.textures.begin(), part.textures.end());
    std::move(part.warnings.begin(), part.warnings.end(), std::back_inserter(scene.warnings));
}

}  // namespace lambert

namespace lambert {

void import_model(const std::filesystem::path& path, ModelStack& stack, Scene& scene,
                  std::optional<Material> material, const ImportOptions& options) {
    InputFiles files;
    const InputFile& file = files.open(path, max_model_bytes(path));
    import_model(files, file, path, stack, scene, std::move(material), options);
}

}  // namespace lambert
