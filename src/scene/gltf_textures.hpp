// glTF base colour and emission textures (pbrMetallicRoughness.baseColorTexture, emissiveTexture)
// for the importer: the texture's image decoded once per file however many materials use it, its
// sampler (glTF's defaults where the file gives none), and the TEXCOORD_n set the textureInfo
// names. A mesh has one set of texture coordinates: the base colour texture's, or the emission
// texture's for a material without one; an emission texture read at another TEXCOORD_n or under
// another KHR_texture_transform than the base colour's is left out with a warning.
//
// Images come from a bufferView (GLB), a data: URI (tinygltf decodes the base64 and hands the
// bytes to capture_gltf_image) or a file beneath the model's folder (InputFiles). Policy:
//  - a uri that resolves outside the model's folder, an image over a budget (its header's
//    dimensions are checked before any pixel is allocated), an image that is corrupt or
//    truncated, a bad sampler value: InputError (exit 3), naming the file, image and reason;
//  - an image file that is not there, an image in a format lambert does not decode (neither PNG
//    nor JPEG: KTX2, WebP), a texture index that names no texture or image: a warning in
//    Scene::warnings naming the material and field, and that colour is drawn with its factor
//    alone, untextured.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "scene/input_files.hpp"
#include "scene/limits.hpp"
#include "scene/scene.hpp"
#include "scene/tinygltf.hpp"

namespace lambert {

// Bytes of the images tinygltf decoded from data: URIs, by image index (bufferView images are
// read later, bounds-checked, from the buffers). `budget` bounds their sum.
struct GltfEmbeddedImages {
    std::map<int, std::vector<unsigned char>> bytes;
    uint64_t budget = 0;
    uint64_t held = 0;
    bool over_budget = false;
};

// tinygltf's image loader: keeps the bytes of a data: URI image (user: GltfEmbeddedImages),
// decodes nothing.
bool capture_gltf_image(tinygltf::Image* image, const int index, std::string* err, std::string* warn, int, int,
                        const unsigned char* bytes, int size, void* user);

struct GltfTextureRef {
    int32_t texture = -1;  // index into Scene::textures
    int texcoord = 0;      // the TEXCOORD_n set it is read at (KHR_texture_transform's texCoord wins)
    // KHR_texture_transform as the affine map uv' = [a b c; d e f] (u, v, 1): translation *
    // rotation * scale of the extension's GLSL (rotation counter-clockwise in uv space), applied to
    // the coordinates when the mesh is built. The identity without the extension.
    std::array<double, 6> transform{1.0, 0.0, 0.0, 0.0, 1.0, 0.0};
    bool operator==(const GltfTextureRef&) const = default;
};

// A material's textures; uv() is the one whose TEXCOORD_n set and transform the mesh's uvs take.
struct GltfMaterialMaps {
    std::optional<GltfTextureRef> base, emission;
    const GltfTextureRef* uv() const { return base ? &*base : emission ? &*emission : nullptr; }
    // Sets the draw's textures (for a mesh that has the uv() coordinates).
    void apply(Draw& d) const {
        d.base_texture = base ? base->texture : -1;
        d.emission_texture = emission ? emission->texture : -1;
    }
};

class GltfTextures {
public:
    GltfTextures(InputFiles& files, const InputFile& gltf, const tinygltf::Model& model, const GltfEmbeddedImages& embedded,
                 Scene& out)
        : files_(files), gltf_(gltf), m_(model), embedded_(embedded), out_(out) {}

    // The textures of material `material` (an index of the file, checked): each nullopt when it
    // has none or it is unusable (then with a warning).
    GltfMaterialMaps maps(int material);
    void warn(const std::string& what) { out_.warnings.push_back(gltf_.name + ": " + what); }
    // Decodes the images the file's materials name as base colour or emission textures, two at a time on
    // std::threads (when there are two or more), for base_color to take as it meets them; what
    // fails is reported there, when a primitive uses the image.
    void prefetch();

private:
    // Into Scene::images; nullopt: unusable (warned, ending with `untextured`: what is drawn instead).
    std::optional<uint32_t> image(int index, const char* untextured);
    std::optional<GltfTextureRef> reference(int material, const tinygltf::TextureInfo& info, const char* field,
                                            const char* untextured);
    TextureSampler sampler(int index) const;
    std::span<const uint8_t> view_bytes(int view, const std::string& ctx) const;
    std::optional<std::span<const uint8_t>> bytes_of(int index, std::string& name, std::string& why) const;
    void read_transform(const tinygltf::TextureInfo& info, const std::string& ctx, GltfTextureRef& ref);

    InputFiles& files_;
    const InputFile& gltf_;
    const tinygltf::Model& m_;
    const GltfEmbeddedImages& embedded_;
    Scene& out_;
    struct Decoded {
        std::shared_ptr<const RgbaImage> pixels;
        std::string error;  // the decoder's refusal, thrown as an InputError when the image is used
        bool done = false;
    };
    std::map<int, Decoded> decoded_;                           // by prefetch()
    std::map<int, std::optional<uint32_t>> images_;            // glTF image -> Scene::images
    std::map<int, GltfMaterialMaps> materials_;                // glTF material -> its textures
};

}  // namespace lambert
