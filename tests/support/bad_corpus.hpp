// The files of the malformed corpus (tests/data/bad) that are in fact usable, with their
// triangle counts (0: not checked). Every other file there, and every file of
// tests/data/bad_scenes, must be refused: by import_model with an InputError
// (test_import_bad) and by `lambert render` with exit 3 (test_bad_corpus).
#pragma once

#include <cstddef>
#include <map>
#include <string>

namespace lambert::test {

// Keys are paths relative to tests/data/bad, with '/'.
inline const std::map<std::string, std::size_t>& usable_bad_files() {
    static const std::map<std::string, std::size_t> usable = {
        // A buffer given by data URI instead of the BIN chunk is allowed.
        {"glb/sdk_CubeNoBuffer.glb", 12},
        {"glb/tinygltf_zero-sized-bin-chunk-issue-440.glb", 1},
        // Their faults lie in texture fields, drawn untextured with a warning (models.md#textures):
        // a textured primitive without TEXCOORD_0; an image file that is not there
        // (CesiumLogoFlat.png), a KHR_texture_transform that is not an object, a normalTexture
        // scale that is not a number, a baseColorTexture index of -1.
        {"gltf/assimp_texcoord_crash.gltf", 10},
        {"gltf/wrongTypes/badExtension.gltf", 12},
        {"gltf/wrongTypes/badNumber.gltf", 12},
        {"gltf/wrongTypes/badUint.gltf", 12},
        // A scene name that is a number; a pbrMetallicRoughness that is an array (default colour).
        {"gltf/wrongTypes/badString.gltf", 12},
        {"gltf/wrongTypes/badObject.gltf", 12},
        // An empty `f` line and an unknown material (default colour).
        {"obj/assimp_malformed2_missing_material.obj", 10},
        {"obj/assimp_box_without_lineending.obj", 12},
        {"obj/tinyobj_issue-161-inconsistent-f.obj", 12},
        {"obj/tinyobj_issue-295-trianguation-failure.obj", 0},
        {"obj/tinyobj_missing_material_file.obj", 36},
        {"obj/trimesh_nancolor.obj", 12},  // NaN in vertex colours, which are ignored
        {"obj/trimesh_notenoughindices.obj", 1},  // the two-vertex face is dropped
        {"obj/trimesh_obj_with_no_face_in_chunk.obj", 1},
        // A map_Kd whose image is not there: drawn untextured with a warning (models.md#obj-texture-maps).
        {"obj/obj-map-missing.obj", 2},
        // The same for a map_Ks, and an emissiveTexture index that names no texture: that colour
        // drawn untextured with a warning.
        {"obj/obj-map-ks-missing.obj", 2},
        {"gltf/emissive-index-out-of-range.gltf", 1},
    };
    return usable;
}

}  // namespace lambert::test
