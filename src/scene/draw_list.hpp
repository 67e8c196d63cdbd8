// DrawList: the scene's draws with what the GPU needs derived once, in double: the normal
// matrix and transform class of every model matrix, and the Features of the whole scene (which
// decide the pipeline variant, see render/variant.hpp).
#pragma once

#include <vector>

#include "math/normal_matrix.hpp"
#include "scene/scene.hpp"

namespace lambert {

struct PreparedDraw {
    // base_texture (and each other map) is -1 unless it names a texture of the scene and the mesh
    // has uvs; an other map is -1 too where the colour it multiplies is black.
    Draw draw;
    NormalMatrix normal;  // of draw.model's upper-left 3x3
};

struct Features {
    bool diffuse = false;         // a light with non-zero diffuse and a draw with non-zero diffuse material
    bool specular = false;        // a light with non-zero specular and a draw with non-zero specular material
    bool general_transform = false;  // some draw is General or Singular: needs the normal matrix
    bool mirrored = false;        // some draw has det < 0 (front face flipped for it)
    bool vertex_colors = false;   // some draw's mesh has vertex colours (Mesh::colors)
    bool textures = false;        // some draw has a base colour texture and its mesh has uvs
    bool emission_maps = false;   // some draw has an emission texture (and uvs, and an emission colour)
    bool specular_maps = false;   // ... a specular texture (and a specular colour)
    bool ambient_maps = false;    // ... an ambient texture (and an ambient colour)
};

struct DrawList {
    std::vector<PreparedDraw> draws;
    Features features;
};

DrawList prepare_draws(const Scene& scene);

}  // namespace lambert
