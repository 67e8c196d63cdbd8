// Procedural meshes with exact analytic normals, centred at the origin.
#pragma once

#include <cstdint>

#include "scene/scene.hpp"

namespace lambert {

// Unit sphere (radius 1): `segments` around the Y axis (>= 3), `rings` from pole to pole (>= 2).
Mesh make_sphere(uint32_t segments, uint32_t rings);
// Axis-aligned cube from -1 to 1 with flat per-face normals (24 vertices, 12 triangles).
Mesh make_cube();
// Square in the XY plane from -1 to 1 facing +Z (normal +Z), two triangles.
Mesh make_quad();

}  // namespace lambert
