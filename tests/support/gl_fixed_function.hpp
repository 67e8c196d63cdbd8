// An independent reference for lambert's per-vertex (Gouraud) mode: the same Scene drawn with
// OpenGL 1.x fixed-function lighting by Mesa through OSMesa (off-screen, on the CPU). Test-only.
//
// Everything GL needs is derived here from the Scene's plain data, with GL's own conventions
// (y up, depth -1..1, light positions transformed by the modelview when specified); nothing of
// lambert's camera or renderer code is used, so a mistake there cannot cancel out.
//
// GL evaluates the classic model per vertex in eye space, clamps each vertex colour to [0, 1]
// and interpolates it. What GL cannot express is refused with std::invalid_argument naming it:
// more than GL_MAX_LIGHTS lights, SpecularModel::Phong, a finite Light::range, glTF's smooth
// cone edge (spot_inner_cutoff < spot_cutoff), shininess or spot exponent outside [0, 128], a
// mesh without one normal per position.
#pragma once

#include <cstdint>
#include <string>

#include <glm/mat4x4.hpp>

#include "image/image.hpp"
#include "math/camera.hpp"
#include "scene/scene.hpp"

namespace lambert::test {

// The frame as GL draws it: RGBA8, rows top to bottom (like lambert's images), alpha 255.
RgbaImage render_fixed_function(const Scene& scene, uint32_t width, uint32_t height);

// The matrices the GL reference loads, computed here from the camera's fields (gluLookAt's and
// gluPerspective's formulas): world -> eye, and eye -> GL clip space (y up, depth -1..1).
glm::dmat4 gl_view_matrix(const Camera& camera);
glm::dmat4 gl_projection_matrix(const Camera& camera, double aspect);

// GL_RENDERER of the OSMesa context (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
std::string gl_renderer_name();

}  // namespace lambert::test
