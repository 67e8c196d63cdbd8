// Why a frame covered no pixel: every triangle of the scene, seen by the frame's camera, sorted
// into the first of these that holds for it (computed in double on the CPU, only once the
// renderer's coverage query came back 0: Renderer::set_coverage_query):
//   outside the view  all three corners beyond one side of the frustum (beside the image, behind
//                     the eye or nearer than the near plane, or past a finite far plane);
//   no area           its corners lie on one line (to 1e-12 relative): nothing to cover;
//   facing away       a single-sided triangle seen from behind, which is culled as a back face
//                     (its corners wind clockwise on screen; a mirrored transform counted);
//   too small         the rest: in view and facing the camera, yet between the sample points.
#pragma once

#include <cstdint>
#include <string>

#include "math/camera.hpp"
#include "scene/scene.hpp"

namespace lambert {

struct EmptyFrameCauses {
    uint64_t triangles = 0;  // drawn by the scene's draws (an instanced mesh counts each time)
    uint64_t outside_view = 0;
    uint64_t no_area = 0;
    uint64_t facing_away = 0;
    uint64_t too_small = 0;
};

EmptyFrameCauses empty_frame_causes(const Scene& scene, const Camera& camera, Extent extent);

// The causes in words, for the warning: "its 1 triangle faces away from the camera ..." or
// "of its 12 triangles, 8 lie outside the view, 4 face away from the camera ...".
std::string describe(const EmptyFrameCauses& causes);

}  // namespace lambert
