#include "scene/gltf_textures.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <new>
#include <span>

#include "image/texture_decode.hpp"
#include "io/optional_thread.hpp"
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
std::span<const uint8_t> GltfTextures::view_bytes(int view, const std::string& ctx) const {
    if (view < 0 || static_cast<std::size_t>(view) >= m_.bufferViews.size())
        throw InputError(ctx + ": bufferView " + std::to_string(view) + " does not exist");
    const tinygltf::BufferView& bv = m_.bufferViews[static_cast<std::size_t>(view)];
    if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= m_.buffers.size())
        throw InputError(ctx + ": bufferView " + std::to_string(view) + ": buffer " + std::to_string(bv.buffer) + " does not exist");
    const std::vector<unsigned char>& data = m_.buffers[static_cast<std::size_t>(bv.buffer)].data;
    if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
        throw InputError(ctx + ": bufferView " + std::to_string(view) + " exceeds the " + std::to_string(data.size()) +
                         " bytes of buffer " + std::to_string(bv.buffer));
    return {data.data() + bv.byteOffset, bv.byteLength};
}

// The encoded bytes of image `index` (which exists) and the name messages give them; nullopt with
// `why` set when there are none to decode (a file that is not there, no data).
std::optional<std::span<const uint8_t>> GltfTextures::bytes_of(int index, std::string& name, std::string& why) const {
    const tinygltf::Image& img = m_.images[static_cast<std::size_t>(index)];
    const std::string ctx = gltf_.name + ": image " + std::to_string(index);
    name = ctx;
    if (const auto e = embedded_.bytes.find(index); e != embedded_.bytes.end()) return std::span<const uint8_t>(e->second);
    if (img.bufferView >= 0) return view_bytes(img.bufferView, ctx);
    if (!img.uri.empty() && img.uri.rfind("data:", 0) != 0) {
        const InputFile* f = files_.open_reference_if_present(gltf_, uri_decode(img.uri), "image " + std::to_string(index) + " uri",
                                                              kMaxTextureFileBytes);
        if (!f) {
            why = "uri '" + quote_input(img.uri) + "' names no file";
            return std::nullopt;
        }
        name = f->name;
        return std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(f->bytes->data()), f->bytes->size());
    }
    why = "has no data lambert can read";
    return std::nullopt;
}

void GltfTextures::prefetch() {
    // The images the materials' base colour textures name, once each, with their bytes. A read
    // that fails is left to image(), which reports it when a primitive uses the image.
    std::vector<int> wanted;
    for (const tinygltf::Material& mat : m_.materials)
        for (const int t : {mat.pbrMetallicRoughness.baseColorTexture.index,
                            mat.extensions.count("KHR_materials_unlit") ? -1 : mat.emissiveTexture.index}) {
            if (t < 0 || static_cast<std::size_t>(t) >= m_.textures.size()) continue;
            const int i = m_.textures[static_cast<std::size_t>(t)].source;
            if (i >= 0 && static_cast<std::size_t>(i) < m_.images.size() && std::find(wanted.begin(), wanted.end(), i) == wanted.end())
                wanted.push_back(i);
        }
    struct Job {
        int index;
        std::span<const uint8_t> bytes;
        std::string name;
    };
    std::vector<Job> jobs;
    for (const int i : wanted) {
        std::string name, why;
        try {
            const auto bytes = bytes_of(i, name, why);
            if (bytes && texture_codec(*bytes) != TextureCodec::Unknown) jobs.push_back({i, *bytes, name});
        } catch (const InputError&) {
        }
    }
    if (jobs.size() < 2) return;  // one image: decoded where it is used
    // Two threads (lambert's CPU budget is two cores) take the jobs in order; none starts one once
    // the images decoded hold more than the scene's texel budget (image() refuses the scene then),
    // so a file of many large images holds at most the budget and two images at once.
    std::vector<Decoded> results(jobs.size());
    std::atomic<std::size_t> next{0};
    std::atomic<uint64_t> texels{0};
    auto work = [&] {
        for (std::size_t k = next++; k < jobs.size() && texels.load() <= kMaxScenePixels; k = next++) {
            try {
                results[k].pixels = std::make_shared<const RgbaImage>(decode_texture(jobs[k].bytes, jobs[k].name));
                texels += uint64_t(results[k].pixels->width) * results[k].pixels->height;
            } catch (const ImageReadError& e) {
                results[k].error = e.what();
            } catch (const std::bad_alloc&) {
                results[k].error = jobs[k].name + ": out of memory while decoding";
            }
            results[k].done = true;
        }
    };
    run_both(work, work);  // without a second thread, the first work() decodes every job
    for (std::size_t k = 0; k < jobs.size(); ++k)
        if (results[k].done) decoded_[jobs[k].index] = std::move(results[k]);
}

std::optional<uint32_t> GltfTextures::image(int index, const char* untextured) {
    if (const auto hit = images_.find(index); hit != images_.end()) return hit->second;
    std::optional<uint32_t>& slot = images_[index];
    const std::string ctx = gltf_.name + ": image " + std::to_string(index);
    if (index < 0 || static_cast<std::size_t>(index) >= m_.images.size()) {
        warn("image " + std::to_string(index) + " does not exist; " + untextured);
        return slot;
    }
    const tinygltf::Image& img = m_.images[static_cast<std::size_t>(index)];
    std::string name, why;
    const std::optional<std::span<const uint8_t>> bytes = bytes_of(index, name, why);
    if (!bytes) {
        warn("image " + std::to_string(index) + " " + why + "; " + untextured);
        return slot;
    }
    if (texture_codec(*bytes) == TextureCodec::Unknown) {
        warn("image " + std::to_string(index) + " is neither a PNG nor a JPEG image (" +
             (img.mimeType.empty() ? std::string("no mimeType") : quote_input(img.mimeType)) + "); " + untextured);
        return slot;
    }
    TextureImage t;
    const auto pre = decoded_.find(index);
    try {
        if (pre != decoded_.end() && !pre->second.error.empty()) throw ImageReadError(pre->second.error);
        t.pixels = pre != decoded_.end() ? pre->second.pixels : std::make_shared<const RgbaImage>(decode_texture(*bytes, name));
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

// KHR_texture_transform on a textureInfo: offset [0, 0], rotation 0 (radians), scale [1, 1] and
// texCoord by default. A malformed extension (not an object, a field of the wrong type or not
// finite) is left out with a warning: the texture is read untransformed.
void GltfTextures::read_transform(const tinygltf::TextureInfo& info, const std::string& ctx, GltfTextureRef& ref) {
    const auto ext = info.extensions.find("KHR_texture_transform");
    if (ext == info.extensions.end()) return;
    const tinygltf::Value& v = ext->second;
    const std::string what = ctx + ": KHR_texture_transform";
    auto number = [](const tinygltf::Value& x, double& out) {
        if (!x.IsNumber()) return false;
        out = x.GetNumberAsDouble();
        return std::isfinite(out);
    };
    auto pair = [&](const char* key, std::array<double, 2>& out) {
        if (!v.Has(key)) return true;
        const tinygltf::Value& a = v.Get(key);
        return a.IsArray() && a.ArrayLen() == 2 && number(a.Get(0), out[0]) && number(a.Get(1), out[1]);
    };
    std::array<double, 2> offset{0.0, 0.0}, scale{1.0, 1.0};
    double rotation = 0.0;
    if (!v.IsObject() || !pair("offset", offset) || !pair("scale", scale) ||
        (v.Has("rotation") && !number(v.Get("rotation"), rotation)) || (v.Has("texCoord") && !v.Get("texCoord").IsInt())) {
        warn(what + " is malformed; the texture is read untransformed");
        return;
    }
    if (v.Has("texCoord")) ref.texcoord = v.Get("texCoord").GetNumberAsInt();
    const double c = std::cos(rotation), s = std::sin(rotation);
    // translation * rotation * scale, rotation = mat3(c, s, 0, -s, c, 0, 0, 0, 1) (column-major).
    ref.transform = {c * scale[0], -s * scale[1], offset[0], s * scale[0], c * scale[1], offset[1]};
}

std::optional<GltfTextureRef> GltfTextures::reference(int material, const tinygltf::TextureInfo& info, const char* field,
                                                       const char* untextured) {
    const std::string ctx = "material " + std::to_string(material) + " " + field;
    if (info.index < 0) return std::nullopt;  // none (or an invalid negative index, which tinygltf keeps)
    if (static_cast<std::size_t>(info.index) >= m_.textures.size()) {
        warn(ctx + ": texture " + std::to_string(info.index) + " does not exist; " + untextured);
        return std::nullopt;
    }
    GltfTextureRef ref{-1, info.texCoord, {1.0, 0.0, 0.0, 0.0, 1.0, 0.0}};
    read_transform(info, ctx, ref);
    if (ref.texcoord < 0 || ref.texcoord > 7) {
        warn(ctx + ": texCoord " + std::to_string(ref.texcoord) + " is not a TEXCOORD set lambert reads; " + untextured);
        return std::nullopt;
    }
    const tinygltf::Texture& tex = m_.textures[static_cast<std::size_t>(info.index)];
    const TextureSampler s = sampler(tex.sampler);
    const std::optional<uint32_t> img = image(tex.source, untextured);
    if (!img) return std::nullopt;
    Texture t;
    t.image = *img;
    t.sampler = s;
    ref.texture = texture_index(out_.textures, t);
    return ref;
}

GltfMaterialMaps GltfTextures::maps(int material) {
    if (material < 0 || static_cast<std::size_t>(material) >= m_.materials.size()) return {};
    if (const auto hit = materials_.find(material); hit != materials_.end()) return hit->second;
    GltfMaterialMaps& slot = materials_[material];
    const tinygltf::Material& mat = m_.materials[static_cast<std::size_t>(material)];
    if (mat.extensions.count("KHR_materials_unlit")) {
        // An unlit surface shows base colour x texel whatever the lights, which lambert draws as
        // its emission (gltf_classic.cpp): the base colour texture is the emission texture, and
        // the material's other textures do not count (KHR_materials_unlit).
        slot.emission = reference(material, mat.pbrMetallicRoughness.baseColorTexture, "baseColorTexture", "drawn untextured");
        return slot;
    }
    slot.base = reference(material, mat.pbrMetallicRoughness.baseColorTexture, "baseColorTexture", "drawn untextured");
    slot.emission = reference(material, mat.emissiveTexture, "emissiveTexture", "the emission is drawn untextured");
    // One set of texture coordinates per mesh (the base colour texture's): an emission texture
    // read at others is left out.
    if (slot.base && slot.emission && (slot.base->texcoord != slot.emission->texcoord || slot.base->transform != slot.emission->transform)) {
        warn("material " + std::to_string(material) + " emissiveTexture: its " +
             (slot.base->texcoord != slot.emission->texcoord ? "texCoord differs" : "KHR_texture_transform differs") +
             " from baseColorTexture's (lambert reads one set of texture coordinates); the emission is drawn untextured");
        slot.emission.reset();
    }
    return slot;
}

}  // namespace lambert
