#include "scene/obj_textures.hpp"

#include <new>
#include <span>

#include "image/texture_decode.hpp"
#include "scene/input_error.hpp"
#include "scene/limits.hpp"

namespace lambert {

glm::vec2 obj_uv(double u, double v, const ObjMaterialTexture& t) {
    return {static_cast<float>(u * t.scale[0] + t.offset[0]), static_cast<float>(1.0 - (v * t.scale[1] + t.offset[1]))};
}

std::optional<uint32_t> ObjTextures::image(const MtlMaps& maps, const MtlMap& map) {
    const std::string where = maps.mtl->name + ": line " + std::to_string(map.line) + ": map_Kd";
    const InputFile* f = files_.open_reference_if_present(*maps.mtl, map.file, "line " + std::to_string(map.line) + " map_Kd",
                                                          kMaxTextureFileBytes);
    if (!f) {
        warn(where + " '" + quote_input(map.file) + "' names no file; drawn untextured");
        return std::nullopt;
    }
    if (const auto hit = images_.find(f->id); hit != images_.end()) return hit->second;
    const std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(f->bytes->data()), f->bytes->size());
    if (texture_codec(bytes) == TextureCodec::Unknown) {
        warn(where + " '" + quote_input(map.file) + "' is neither a PNG nor a JPEG image; drawn untextured");
        return std::nullopt;
    }
    TextureImage t;
    try {
        t.pixels = std::make_shared<const RgbaImage>(decode_texture(bytes, f->name));
    } catch (const ImageReadError& e) {
        throw InputError(std::string(e.what()) + " (" + where + ")");
    } catch (const std::bad_alloc&) {
        throw InputError(f->name + ": out of memory while decoding (" + where + ")");
    }
    uint64_t total = uint64_t(t.pixels->width) * t.pixels->height;
    for (const TextureImage& other : out_.images) total += uint64_t(other.pixels->width) * other.pixels->height;
    if (total > kMaxScenePixels)
        throw InputError(where + ": the scene's texture images hold more than " + std::to_string(kMaxScenePixels) + " pixels in all");
    t.name = f->name;
    const auto index = static_cast<uint32_t>(out_.images.size());
    out_.images.push_back(std::move(t));
    images_.emplace(f->id, index);
    return index;
}

ObjMaterialTexture ObjTextures::resolve(const MtlMaps& maps) {
    ObjMaterialTexture out;
    if (!maps.mtl) return out;
    for (const std::optional<MtlMap>* m : {&maps.ka, &maps.kd, &maps.ks, &maps.ke})
        if (*m)
            for (const std::string& note : (*m)->notes) warn(note);
    const auto where = [&](const MtlMap& m, const char* key) {
        return maps.mtl->name + ": line " + std::to_string(m.line) + ": " + key;
    };
    if (maps.ks && !maps.ks->file.empty())
        warn(where(*maps.ks, "map_Ks") + " is not drawn: lambert textures the diffuse and ambient colours only");
    if (maps.ke && !maps.ke->file.empty())
        warn(where(*maps.ke, "map_Ke") + " is not drawn: lambert textures the diffuse and ambient colours only");
    if (!maps.kd || maps.kd->file.empty()) {
        if (maps.ka && !maps.ka->file.empty())
            warn(where(*maps.ka, "map_Ka") + " without a map_Kd is not drawn; the ambient colour is untextured");
        return out;
    }
    const MtlMap& kd = *maps.kd;
    const std::optional<uint32_t> img = image(maps, kd);
    if (!img) return out;
    if (maps.ka && !maps.ka->file.empty()) {
        const MtlMap& ka = *maps.ka;
        const InputFile* f = files_.open_reference_if_present(*maps.mtl, ka.file, "line " + std::to_string(ka.line) + " map_Ka",
                                                              kMaxTextureFileBytes);
        const auto same = f ? images_.find(f->id) : images_.end();
        out.ambient_map = same != images_.end() && same->second == *img && ka.offset[0] == kd.offset[0] &&
                          ka.offset[1] == kd.offset[1] && ka.scale[0] == kd.scale[0] && ka.scale[1] == kd.scale[1] &&
                          ka.clamp == kd.clamp;
        if (!out.ambient_map)
            warn(where(ka, "map_Ka") + " differs from map_Kd (another image or other options) and is not drawn; "
                                       "lambert reads one texture per material");
    }
    Texture t;
    t.image = *img;
    if (kd.clamp) t.sampler.wrap_u = t.sampler.wrap_v = TextureWrap::ClampToEdge;
    const int32_t id = texture_index(out_.textures, t);
    out.texture = id;
    out.offset[0] = kd.offset[0];
    out.offset[1] = kd.offset[1];
    out.scale[0] = kd.scale[0];
    out.scale[1] = kd.scale[1];
    return out;
}

}  // namespace lambert
