// The texture maps of an OBJ file's materials for the importer (scene/obj_import.cpp): map_Kd,
// drawn as the draw's base colour texture, which multiplies Kd and, where the ambient colour
// follows the diffuse one, Ka (Ka absent or 0 0 0, or a map_Ka naming the same image with the
// same options). Images are decoded once per file however many materials name them, as sRGB
// (a colour map). Policy, as for glTF's images (scene/gltf_textures.hpp):
//  - a map whose file resolves outside the folder of the .mtl that names it, an image over a
//    budget, corrupt or truncated: InputError (exit 3) naming the .mtl, line and reason;
//  - a map whose file is not there, an image neither PNG nor JPEG, a statement without a file
//    name: a warning (Scene::warnings) naming the .mtl and line; the material is drawn untextured;
//  - map_Ks and map_Ke, and a map_Ka that differs from map_Kd, are not drawn: a warning each.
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
    double offset[2] = {0.0, 0.0};
    double scale[2] = {1.0, 1.0};
};

class ObjTextures {
public:
    ObjTextures(InputFiles& files, Scene& out) : files_(files), out_(out) {}
    // The texture of a material with these maps (all of a material's notes and warnings once).
    ObjMaterialTexture resolve(const MtlMaps& maps);

private:
    std::optional<uint32_t> image(const MtlMaps& maps, const MtlMap& map);  // into Scene::images
    void warn(const std::string& what) { out_.warnings.push_back(what); }

    InputFiles& files_;
    Scene& out_;
    std::map<std::pair<uint64_t, uint64_t>, uint32_t> images_;  // file id -> Scene::images
};

// The texture coordinate of OBJ's (u, v) under `t` (see ObjMaterialTexture).
glm::vec2 obj_uv(double u, double v, const ObjMaterialTexture& t);

}  // namespace lambert
