// The built-in scene `lambert render` draws without a scene file: a small hierarchy placed with
// ModelStack push/pop, including a rotated, non-uniformly scaled sphere (where normals by the
// model matrix would visibly shade wrong), lit by ambient light and one directional light.
#pragma once

#include "scene/scene.hpp"

namespace lambert {

Scene make_default_scene();

}  // namespace lambert
