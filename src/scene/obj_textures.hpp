// The texture maps of an OBJ file's materials for the importer (scene/obj_import.cpp): map_Kd,
// drawn as the draw's base colour texture, which multiplies Kd and, where the ambient colour
// follows the diffuse one, Ka (Ka absent or 0 0 0, or a map_Ka naming the same image with the
// same options); map_Ke times Ke as the emission, map_Ks times Ks as the specular colour, and any
// other map_Ka times Ka as the ambient colour. A mesh has one set of texture coordinates: map_Kd's
// -o/-s, or without map_Kd those of the first other map drawn (map_Ke, map_Ks, map_Ka); a map
// with other -o/-s is left out with a warning. Images are decoded once per file however many
// materials name them, as sRGB (colour maps, as exporters write them). Policy, as for glTF's
// images (scene/gltf_textures.hpp):
//  - a map whose file resolves outside the folder of the .mtl that names it, an image over a
//    budget, corrupt or truncated: InputError (exit 3) naming the .mtl, line and reason;
//  - a map whose file is not there, an image neither PNG nor JPEG, a statement without a file
//    name: a warning (Scene::warnings) naming the .mtl, line and statement; that colour is drawn
//    untextured.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scene/input_files.hpp"
#include "scene/mtl_maps.hpp"
#include "scene/scene.hpp"

namespace lambert {

// How a material's faces read their texture: uv = (u * scale + offset, 1 - (v * scale + offset)),
// OBJ's v (up) flipped to the image's rows (glTF's v, down).
struct ObjMaterialTexture {
    int32_t texture = -1;  // into Scene::textures; -1: the material is drawn untextured
    bool ambient_map = false;  // map_Ka names the same image with the same options as map_Kd
    int32_t emission = -1, specular = -1, ambient = -1;  // map_Ke, map_Ks, another map_Ka (Scene::textures)
    bool uvs() const { return texture >= 0 || emission >= 0 || specular >= 0 || ambient >= 0; }  // the mesh gets uvs
    double offset[2] = {0.0, 0.0};
    double scale[2] = {1.0, 1.0};
};

class ObjTextures {
public:
    ObjTextures(InputFiles& files, Scene& out) : files_(files), out_(out) {}
    // The texture of a material with these maps (all of a material's notes and warnings once).
    ObjMaterialTexture resolve(const MtlMaps& maps);

private:
    // Into Scene::images; nullopt: not drawn (warned, ending with `untextured`).
    std::optional<uint32_t> image(const MtlMaps& maps, const MtlMap& map, const char* key, const char* untextured);
    void warn(const std::string& what) { out_.warnings.push_back(what); }

    InputFiles& files_;
    Scene& out_;
    std::map<std::pair<uint64_t, uint64_t>, uint32_t> images_;  // file id -> Scene::images
};

// The texture coordinate of OBJ's (u, v) under `t` (see ObjMaterialTexture).
glm::vec2 obj_uv(double u, double v, const ObjMaterialTexture& t);

}  // namespace lambert
