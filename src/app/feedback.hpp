// What `render` tells the user on stderr besides errors (docs/cli.md#feedback): the progress of a
// capture, its summary line, and the warning for a frame that covers no pixel.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "math/camera.hpp"
#include "scene/scene.hpp"

namespace lambert {

// The progress callback of a --frames capture (render/capture.hpp): on a terminal a bar redrawn
// in place; otherwise a line each time another tenth of the frames is queued for writing, e.g.
// "lambert: 30% (30 of 100 frames)", and "100%" once every file is written.
std::function<void(uint32_t done, uint32_t total)> capture_progress(bool terminal);

// "lambert: warning: <what> covers no pixel (the image is background only): <why>", the causes
// found by empty_frame_causes (render/empty_frame.hpp) for `scene` seen by `camera`.
void warn_empty(const Scene& scene, const Camera& camera, Extent extent, const std::string& what);

// "lambert: warning: <w>" for each of scene.warnings (what the importers could not use but did
// not refuse, e.g. a texture image that is not there: drawn untextured).
void warn_scene(const Scene& scene);

}  // namespace lambert
