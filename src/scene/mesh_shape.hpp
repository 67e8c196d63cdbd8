// Whether a mesh is the boundary of solids, so that a renderer may cull its back faces even
// when the material asks for both sides (glTF `doubleSided`, which Blender's exporter sets on
// nearly everything).
//
// Why this is safe: take a mesh that is closed and consistently wound (every edge, vertices
// welded by position, has exactly one twin running the other way) and whose front faces point
// out of the solid it bounds. Seen from a point outside that solid, every ray that meets it
// enters through a front face before any back face, so the nearest surface at each pixel is a
// front face. And the rasterizer's snapped triangles of such a mesh cover each pixel centre
// as often with front faces as with back faces (crossing a snapped edge changes both counts
// alike, and far away both are 0), so dropping the back faces loses no coverage. The only
// pixels that can change are depth ties at the silhouette, where rounding can let a back face
// win without culling; culling then shows the front face that the exact geometry has there.
// The renderer must still check per draw that the eye is outside the solid and that the near
// plane cuts none of it (render/frustum.hpp, beyond_near_plane).
//
// "Front faces point out" is checked per component — triangles joined across shared edges, so
// shells that only touch at a vertex count apart — as a positive signed volume. That proves it
// for a component that does not pass through itself; a self-intersecting component with an
// inside-out part could pass the test and lose that part's back faces.
// Such a mesh already shows holes when drawn single-sided; `lambert render --draw-back-faces`
// turns the optimization off.
#pragma once

#include <cstdint>

#include "scene/scene.hpp"

namespace lambert {

struct MeshShape {
    bool closed = false;      // every welded edge has exactly one twin of opposite direction
    bool outward = false;     // closed, and every connected component has a positive volume
    uint32_t components = 0;  // edge-connected components of the welded, non-degenerate triangles
    bool analysed = false;    // false: empty, or above kShapeAnalysisMaxTriangles
};

// Meshes above this many triangles are not analysed (reported as neither closed nor outward):
// the analysis costs ~0.2 us a triangle (1.8 ms for 10,600, 52 ms for 261k; O(n log valence)),
// which for a one-shot render of a huge double-sided mesh would cost more than culling saves.
inline constexpr std::size_t kShapeAnalysisMaxTriangles = std::size_t(1) << 19;

// Welds vertices with bitwise-equal positions (meshoptimizer's shadow index buffer), drops the
// triangles that repeat a welded vertex (they cover no pixels), checks every directed edge for
// exactly one twin (joining the two triangles into one component), then sums each component's
// signed volume in double, relative to one of its vertices; a component whose volume is not above 1e-6 of its radius cubed (a flat shell,
// an inside-out one) makes the mesh not outward.
MeshShape analyse_shape(const Mesh& mesh);

}  // namespace lambert
