#include "scene/gltf_textures.hpp"

#include <span>

#include "image/texture_decode.hpp"
#include "scene/gltf_prescan.hpp"
#include "scene/input_error.hpp"

namespace lambert {

bool capture_gltf_image(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                        const unsigned char* bytes, int size, void* user) {
    auto* e = static_cast<GltfEmbeddedImages*>(user);
    // A bufferView image is read from the buffers later, with its bounds checked (tinygltf does
    // not check them before it calls here): nothing is read from `bytes` now.
    if (image->bufferView >= 0 || size <= 0) return true;
    e->held += uint64_t(size);
    if (e->held > e->budget) {
        e->over_budget = true;
        if (err) *err += "the images of data: URIs hold more bytes than the input's budget\n";
        return false;
    }
    e->bytes[index].assign(bytes, bytes + size);
    return true;
}

namespace {

TextureWrap wrap_of(int mode, const std::string& ctx) {
    switch (mode) {
        case TINYGLTF_TEXTURE_WRAP_REPEAT: return TextureWrap::Repeat;
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return TextureWrap::ClampToEdge;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return TextureWrap::MirroredRepeat;
        default: throw InputError(ctx + " " + std::to_string(mode) + " is not a glTF wrap mode (33071, 33648, 10497)");
    }
}

}  // namespace

// glTF's sampler, or its defaults: REPEAT both ways. The filters have no default in glTF; lambert
// then filters trilinearly (LINEAR, LINEAR_MIPMAP_LINEAR), as viewers commonly do.
TextureSampler GltfTextures::sampler(int index) const {
    TextureSampler s;
    if (index < 0) return s;
    const std::string ctx = gltf_.name + ": sampler " + std::to_string(index);
    if (static_cast<std::size_t>(index) >= m_.samplers.size()) throw InputError(ctx + " does not exist");
    const tinygltf::Sampler& g = m_.samplers[static_cast<std::size_t>(index)];
    switch (g.magFilter) {
        case -1: break;
        case TINYGLTF_TEXTURE_FILTER_NEAREST: s.mag = TextureFilter::Nearest; break;
        case TINYGLTF_TEXTURE_FILTER_LINEAR: s.mag = TextureFilter::Linear; break;
        default: throw InputError(ctx + ": magFilter " + std::to_string(g.magFilter) + " is not NEAREST (9728) or LINEAR (9729)");
    }
    switch (g.minFilter) {
        case -1: break;
        case TINYGLTF_TEXTURE_FILTER_NEAREST: s.min = TextureFilter::Nearest; s.mipmaps = false; break;
        case TINYGLTF_TEXTURE_FILTER_LINEAR: s.min = TextureFilter::Linear; s.mipmaps = false; break;
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST: s.min = s.mip = TextureFilter::Nearest; break;
        case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST: s.min = TextureFilter::Linear; s.mip = TextureFilter::Nearest; break;
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR: s.min = TextureFilter::Nearest; s.mip = TextureFilter::Linear; break;
        case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR: s.min = s.mip = TextureFilter::Linear; break;
        default: throw InputError(ctx + ": minFilter " + std::to_string(g.minFilter) + " is not a glTF minification filter");
    }
    s.wrap_u = wrap_of(g.wrapS, ctx + ": wrapS");
    s.wrap_v = wrap_of(g.wrapT, ctx + ": wrapT");
    return s;
}

// The bytes of buffer view `view`, all inside their buffer.
std::vector<unsigned char> GltfTextures::view_bytes(int view, const std::string& ctx) const {
    if (view < 0 || static_cast<std::size_t>(view) >= m_.bufferViews.size())
        throw InputError(ctx + ": bufferView " + std::to_string(view) + " does not exist");
    const tinygltf::BufferView& bv = m_.bufferViews[static_cast<std::size_t>(view)];
    if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= m_.buffers.size())
        throw InputError(ctx + ": bufferView " + std::to_string(view) + ": buffer " + std::to_string(bv.buffer) + " does not exist");
    const std::vector<unsigned char>& data = m_.buffers[static_cast<std::size_t>(bv.buffer)].data;
    if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
        throw InputError(ctx + ": bufferView " + std::to_string(view) + " exceeds the " + std::to_string(data.size()) +
                         " bytes of buffer " + std::to_string(bv.buffer));
    const auto* p = data.data() + bv.byteOffset;
    return {p, p + bv.byteLength};
}

std::optional<uint32_t> GltfTextures::image(int index) {
    if (const auto hit = images_.find(index); hit != images_.end()) return hit->second;
    std::optional<uint32_t>& slot = images_[index];
    const std::string ctx = gltf_.name + ": image " + std::to_string(index);
    if (index < 0 || static_cast<std::size_t>(index) >= m_.images.size()) {
        warn("image " + std::to_string(index) + " does not exist; drawn untextured");
        return slot;
    }
    const tinygltf::Image& img = m_.images[static_cast<std::size_t>(index)];
    std::vector<unsigned char> bytes;
    std::string name = ctx;
    if (const auto e = embedded_.bytes.find(index); e != embedded_.bytes.end()) {
        bytes = e->second;
    } else if (img.bufferView >= 0) {
        bytes = view_bytes(img.bufferView, ctx);
    } else if (!img.uri.empty() && img.uri.rfind("data:", 0) != 0) {
        const InputFile* f = files_.open_reference_if_present(gltf_, uri_decode(img.uri), "image " + std::to_string(index) + " uri",
                                                              kMaxTextureFileBytes);
        if (!f) {
            warn("image " + std::to_string(index) + " uri '" + quote_input(img.uri) + "' names no file; drawn untextured");
            return slot;
        }
        bytes.assign(f->bytes->begin(), f->bytes->end());
        name = f->name;
    } else {
        warn("image " + std::to_string(index) + " has no data lambert can read; drawn untextured");
        return slot;
    }
    const std::span<const uint8_t> view(bytes.data(), bytes.size());
    if (texture_codec(view) == TextureCodec::Unknown) {
        warn("image " + std::to_string(index) + " is neither a PNG nor a JPEG image (" +
             (img.mimeType.empty() ? std::string("no mimeType") : quote_input(img.mimeType)) + "); drawn untextured");
        return slot;
    }
    TextureImage t;
    try {
        t.pixels = std::make_shared<const RgbaImage>(decode_texture(view, name));
    } catch (const ImageReadError& e) {
        throw InputError(std::string(e.what()) + (name == ctx ? "" : " (" + ctx + ")"));
    }
    uint64_t total = uint64_t(t.pixels->width) * t.pixels->height;
    for (const TextureImage& other : out_.images) total += uint64_t(other.pixels->width) * other.pixels->height;
    if (total > kMaxScenePixels)
        throw InputError(ctx + ": the scene's texture images hold more than " + std::to_string(kMaxScenePixels) + " pixels in all");
    t.name = name;
    slot = static_cast<uint32_t>(out_.images.size());
    out_.images.push_back(std::move(t));
    return slot;
}

std::optional<GltfTextureRef> GltfTextures::base_color(int material) {
    if (material < 0 || static_cast<std::size_t>(material) >= m_.materials.size()) return std::nullopt;
    if (const auto hit = materials_.find(material); hit != materials_.end()) return hit->second;
    std::optional<GltfTextureRef>& slot = materials_[material];
    const tinygltf::Material& mat = m_.materials[static_cast<std::size_t>(material)];
    const tinygltf::TextureInfo& info = mat.pbrMetallicRoughness.baseColorTexture;
    const std::string ctx = "material " + std::to_string(material) + " baseColorTexture";
    if (info.index < 0) return slot;  // none (or an invalid negative index, which tinygltf keeps)
    if (static_cast<std::size_t>(info.index) >= m_.textures.size()) {
        warn(ctx + ": texture " + std::to_string(info.index) + " does not exist; drawn untextured");
        return slot;
    }
    if (mat.extensions.count("KHR_materials_unlit")) {
        warn(ctx + ": an unlit material's texture is not drawn (lambert's unlit surface is its emission)");
        return slot;
    }
    if (info.texCoord < 0 || info.texCoord > 7) {
        warn(ctx + ": texCoord " + std::to_string(info.texCoord) + " is not a TEXCOORD set lambert reads; drawn untextured");
        return slot;
    }
    const tinygltf::Texture& tex = m_.textures[static_cast<std::size_t>(info.index)];
    const TextureSampler s = sampler(tex.sampler);
    const std::optional<uint32_t> img = image(tex.source);
    if (!img) return slot;
    Texture t;
    t.image = *img;
    t.sampler = s;
    int32_t id = -1;
    for (std::size_t i = 0; i < out_.textures.size() && id < 0; ++i)
        if (out_.textures[i] == t) id = static_cast<int32_t>(i);
    if (id < 0) {
        id = static_cast<int32_t>(out_.textures.size());
        out_.textures.push_back(t);
    }
    slot = GltfTextureRef{id, info.texCoord};
    return slot;
}

}  // namespace lambert
