// Wavefront OBJ importer, built on tinyobjloader (parsing only: triangulation, index checks and
// normals are done here).
#pragma once

#include <filesystem>
#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "scene/input_files.hpp"
#include "scene/model_import.hpp"
#include "scene/scene.hpp"

namespace lambert {

// Appends the OBJ file's faces to `out`: one Mesh and one Draw (with `model`) per (object/group,
// material) pair, in file order. Polygons of any shape (n-gons, concave) are ear-clipped.
// Missing normals are computed: smooth (area-weighted, within each smoothing group when the file
// has `s` statements; `s off`/`s 0` faces flat) or, with flat_normals, flat everywhere. Given
// `vn` normals are used as they are (normalized); a face with a missing or dangling normal
// reference gets computed normals instead. Material: the .mtl's Ka, Kd, Ks, Ns and Ke (see
// obj_import.cpp for the mapping), the default Draw material without one (a missing .mtl or
// unknown usemtl is not an error), or `material` when set.
// Faces with fewer than 3 vertices are dropped; `l` and `p` elements are ignored. mtllib files
// are opened through `files`, beneath the OBJ file's folder.
// Throws InputError("<path>: ...") for anything unusable: parse errors (with the line), UTF-16
// or binary text, out-of-range vertex indices, NaN/infinite coordinates, faces of more than 255
// vertices (tinyobjloader's limit), a file with no faces, more objects with faces than
// options.max_draws (checked before tinyobjloader parses), an mtllib outside the folder.
void import_obj(InputFiles& files, const InputFile& obj, Scene& out, const glm::dmat4& model,
                std::optional<Material> material, const ImportOptions& options);

}  // namespace lambert
