// DrawList: the scene's draws with what the GPU needs derived once, in double: the normal
// matrix and transform class of every model matrix, and the Features of the whole scene (which
// decide the pipeline variant, see render/variant.hpp).
#pragma once

#include <vector>

#include "math/normal_matrix.hpp"
#include "scene/scene.hpp"

namespace lambert {

struct PreparedDraw {
    Draw draw;  // base_texture is -1 unless it names a texture of the scene and the mesh has uvs
    NormalMatrix normal;  // of draw.model's upper-left 3x3
};

struct Features {
    bool diffuse = false;         // a light with non-zero diffuse and a draw with non-zero diffuse material
    bool specular = false;        // a light with non-zero specular and a draw with non-zero specular material
    bool general_transform = false;  // some draw is General or Singular: needs the normal matrix
    bool mirrored = false;        // some draw has det < 0 (front face flipped for it)
    bool vertex_colors = false;   // some draw's mesh has vertex colours (Mesh::colors)
    bool textures = false;        // some draw has a base colour texture and its mesh has uvs
};

struct DrawList {
    std::vector<PreparedDraw> draws;
    Features features;
};

DrawList prepare_draws(const Scene& scene);

}  // namespace lambert
