// The camera rays of the CPU references (tests, bench accuracy), built without the renderer's
// projection and view code (math/camera.cpp): a reference that derived its rays from the very
// matrices it checks would agree with a wrong field of view, aspect or orientation.
//
// The ray through framebuffer point (px, py) (pixel centres at +0.5, y pointing down, as Vulkan
// stores the image) leaves the eye along
//     forward + x * tan(fov_y / 2) * aspect * right - y * tan(fov_y / 2) * true_up,
// with x = 2 px / width - 1 and y = 2 py / height - 1 in [-1, 1], forward = unit(target - eye),
// right = unit(forward x up) and true_up = right x forward: the pinhole camera of a perspective
// projection, from the camera's fields alone.
#pragma once

#include "math/camera.hpp"

namespace lambert {

Ray reference_ray(const Camera& cam, Extent extent, double px, double py);

}  // namespace lambert
