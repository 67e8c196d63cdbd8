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
// Square in the XZ plane from -1 to 1 facing +Y (a floor), two triangles.
Mesh make_plane();
// Closed cylinder of radius 1 around the Y axis from y = -1 to 1, `segments` (>= 3) around,
// smooth side normals and flat caps.
Mesh make_cylinder(uint32_t segments);
// Torus around the Y axis: tube centre at distance `major` from the axis, tube radius `minor`
// (0 < minor < major), `segments` (>= 3) around the axis and `rings` (>= 3) around the tube.
Mesh make_torus(double major, double minor, uint32_t segments, uint32_t rings);

}  // namespace lambert
