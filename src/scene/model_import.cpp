#include "scene/model_import.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <limits>
#include <system_error>

#include "scene/gltf_import.hpp"
#include "scene/input_error.hpp"
#include "scene/obj_import.hpp"

namespace lambert {

std::string read_model_file(const std::filesystem::path& path, std::uintmax_t max_bytes) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) throw InputError(path.string() + ": no such file");
    if (!std::filesystem::is_regular_file(status)) throw InputError(path.string() + ": not a regular file");
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) throw InputError(path.string() + ": cannot read the file size: " + ec.message());
    if (size > max_bytes)
        throw InputError(path.string() + ": " + std::to_string(size) + " bytes is larger than the " +
                         std::to_string(max_bytes) + " bytes a model file may have");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string() + ": cannot open the file for reading");
    std::string bytes(static_cast<std::size_t>(size), '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(size));
    if (in.gcount() != static_cast<std::streamsize>(size)) throw InputError(path.string() + ": read error");
    return bytes;
}

std::string one_line(std::string s, const char* fallback) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
    for (std::size_t at; (at = s.find('\n')) != std::string::npos;) s.replace(at, 1, "; ");
    return s.empty() ? fallback : s;
}

void import_model(const std::filesystem::path& path, ModelStack& stack, Scene& scene,
                  std::optional<glm::dvec3> color, const ImportOptions& options) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });

    // Import into a scratch scene so that a throw leaves `scene` untouched; the importers keep
    // the stack balanced themselves (RAII frames), checked once more here.
    Scene part;
    part.lighting.lights.clear();
    const std::size_t depth = stack.depth();
    if (ext == ".gltf" || ext == ".glb") {
        import_gltf(path, stack, part, color);
    } else if (ext == ".obj") {
        import_obj(path, part, stack.top(), color, options.obj_flat_normals);
    } else {
        throw InputError(path.string() + ": unknown model format '" + ext + "' (expected .gltf, .glb or .obj)");
    }
    if (stack.depth() != depth) throw std::logic_error("import_model: importer left the ModelStack unbalanced");
    if (part.draws.empty()) throw InputError(path.string() + ": nothing to draw (no triangles)");

    const std::size_t base = scene.meshes.size();
    if (base + part.meshes.size() > std::numeric_limits<uint32_t>::max())
        throw InputError(path.string() + ": too many meshes in the scene");
    scene.meshes.reserve(base + part.meshes.size());
    scene.draws.reserve(scene.draws.size() + part.draws.size());
    scene.lighting.lights.reserve(scene.lighting.lights.size() + part.lighting.lights.size());
    for (Draw& d : part.draws) d.mesh += static_cast<uint32_t>(base);
    // Only nothrow moves from here on (after the reserves), so the strong guarantee holds.
    std::move(part.meshes.begin(), part.meshes.end(), std::back_inserter(scene.meshes));
    scene.draws.insert(scene.draws.end(), part.draws.begin(), part.draws.end());
    scene.lighting.lights.insert(scene.lighting.lights.end(), part.lighting.lights.begin(),
                                 part.lighting.lights.end());
}

}  // namespace lambert
