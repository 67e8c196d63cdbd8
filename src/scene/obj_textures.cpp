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

std::optional<uint32_t> ObjTextures::image(const MtlMaps& maps, const MtlMap& map, const char* key, const char* untextured) {
    const std::string where = maps.mtl->name + ": line " + std::to_string(map.line) + ": " + key;
    const InputFile* f = files_.open_reference_if_present(*maps.mtl, map.file, "line " + std::to_string(map.line) + " " + key,
                                                          kMaxTextureFileBytes);
    if (!f) {
        warn(where + " '" + quote_input(map.file) + "' names no file; " + untextured);
        return std::nullopt;
    }
    if (const auto hit = images_.find(f->id); hit != images_.end()) return hit->second;
    const std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(f->bytes->data()), f->bytes->size());
    if (texture_codec(bytes) == TextureCodec::Unknown) {
        warn(where + " '" + quote_input(map.file) + "' is neither a PNG nor a JPEG image; " + untextured);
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

namespace {

bool same_coordinates(const MtlMap& a, const MtlMap& b) {
    return a.offset[0] == b.offset[0] && a.offset[1] == b.offset[1] && a.scale[0] == b.scale[0] && a.scale[1] == b.scale[1];
}

}  // namespace

ObjMaterialTexture ObjTextures::resolve(const MtlMaps& maps) {
    ObjMaterialTexture out;
    if (!maps.mtl) return out;
    for (const std::optional<MtlMap>* m : {&maps.ka, &maps.kd, &maps.ks, &maps.ke})
        if (*m)
            for (const std::string& note : (*m)->notes) warn(note);
    const auto where = [&](const MtlMap& m, const char* key) {
        return maps.mtl->name + ": line " + std::to_string(m.line) + ": " + key;
    };
    // The map whose -o/-s the texture coordinates take: map_Kd's, else the first other map drawn
    // (map_Ke, map_Ks, map_Ka); another map with other -o/-s is left out.
    const MtlMap* uv = nullptr;
    const char* uv_key = "";
    const auto texture_of = [&](const std::optional<MtlMap>& m, const char* key, const char* untextured) -> int32_t {
        if (!m || m->file.empty()) return -1;
        if (uv && !same_coordinates(*m, *uv)) {
            warn(where(*m, key) + " has other -o/-s options than " + uv_key +
                 " (lambert reads one set of texture coordinates); " + untextured);
            return -1;
        }
        const std::optional<uint32_t> img = image(maps, *m, key, untextured);
        if (!img) return -1;
        Texture t;
        t.image = *img;
        if (m->clamp) t.sampler.wrap_u = t.sampler.wrap_v = TextureWrap::ClampToEdge;
        if (!uv) {
            uv = &*m;
            uv_key = key;
            out.offset[0] = m->offset[0];
            out.offset[1] = m->offset[1];
            out.scale[0] = m->scale[0];
            out.scale[1] = m->scale[1];
        }
        return texture_index(out_.textures, t);
    };
    out.texture = texture_of(maps.kd, "map_Kd", "drawn untextured");
    // map_Ka naming the same image with the same options as map_Kd: the ambient colour follows
    // the base texture. Any other map_Ka is the ambient colour's own texture.
    if (out.texture >= 0 && maps.ka && !maps.ka->file.empty()) {
        const MtlMap& ka = *maps.ka, &kd = *maps.kd;
        const InputFile* f = files_.open_reference_if_present(*maps.mtl, ka.file, "line " + std::to_string(ka.line) + " map_Ka",
                                                              kMaxTextureFileBytes);
        const auto same = f ? images_.find(f->id) : images_.end();
        out.ambient_map = same != images_.end() && same->second == out_.textures[std::size_t(out.texture)].image &&
                          same_coordinates(ka, kd) && ka.clamp == kd.clamp;
    }
    out.emission = texture_of(maps.ke, "map_Ke", "the emission is drawn untextured");
    out.specular = texture_of(maps.ks, "map_Ks", "the specular colour is drawn untextured");
    if (!out.ambient_map) out.ambient = texture_of(maps.ka, "map_Ka", "the ambient colour is drawn untextured");
    return out;
}

}  // namespace lambert
