// Mesh tools shared by the model importers: primitive conversion to triangle lists, polygon
// triangulation, normal generation and validation. Everything here keeps the project's winding
// convention: a triangle (a, b, c) is front-facing when a -> b -> c runs counter-clockwise seen
// from the side its normal points to, i.e. its normal is normalize(cross(b - a, c - a)).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/scene.hpp"

namespace lambert {

// cross(b - a, c - a): the triangle's normal direction with length twice its area.
glm::dvec3 area_normal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// Triangle list for a glTF TRIANGLE_STRIP: triangle i is (v[i], v[i+1], v[i+2]) for even i and
// (v[i+1], v[i], v[i+2]) for odd i, so that every triangle winds like the first one.
std::vector<uint32_t> strip_to_list(std::span<const uint32_t> strip);
// Triangle list for a glTF TRIANGLE_FAN: triangle i is (v[i+1], v[i+2], v[0]).
std::vector<uint32_t> fan_to_list(std::span<const uint32_t> fan);
// Removes the triangles of a list that repeat an index (strip stitching, degenerate faces) or
// whose corners share a position exactly: the same input gives the same clip-space vertex, so
// such a triangle has zero area after any transform, covers no pixels and has no normal.
// (A hostile file of a million all-zero triangles then costs nothing downstream.) Indices must
// be < positions.size() (validate_mesh first); a trailing partial triangle is an error for the
// caller to report before this is called.
void drop_degenerate(std::vector<uint32_t>& triangles, std::span<const glm::vec3> positions);

// Triangulates one simple polygon (convex or concave, possibly non-planar, vertices in order)
// by ear clipping in the polygon's best-fit plane (Newell normal). Returns (n - 2) triangles as
// indices into `polygon`, each winding the same way as the polygon. Self-intersecting or
// degenerate input still gives n - 2 triangles (the clipper then takes the least bad ear), so
// the call always terminates in O(n^2) steps per clipped ear at worst.
std::vector<uint32_t> triangulate_polygon(std::span<const glm::dvec3> polygon);

// One unit normal per vertex: the area-weighted average of the normals of the triangles that
// use the vertex. A vertex whose sum cancels out, or that no triangle uses, gets the normal of
// its first non-degenerate triangle, else +Z.
std::vector<glm::vec3> smooth_normals(std::span<const glm::vec3> positions,
                                      std::span<const uint32_t> triangles);
// One unit normal per corner of `triangles` (indices into `positions`), corner k of the list
// getting out[k]: the area-weighted average of the normals of the triangles that use the
// corner's vertex and whose normal lies within `crease_degrees` of the corner's own triangle's
// (which always counts), summed in triangle order. 180 gives smooth_normals' normal at every
// corner; below the smallest angle between neighbours, each triangle's own normal. A
// degenerate triangle's corners get smooth_normals' fallback.
std::vector<glm::vec3> crease_normals(std::span<const glm::vec3> positions, std::span<const uint32_t> triangles,
                                      double crease_degrees);
// Gives every triangle its own three vertices carrying the triangle's face normal (what a
// faceted look needs). Replaces positions, normals, colours (when present) and indices; a
// degenerate triangle gets +Z.
void make_flat(Mesh& mesh);

// Throws InputError("<context>: ...") unless: every position is finite, indices.size() is a
// multiple of 3, every index < positions.size(), normals is empty or one finite normal per
// position, and colors is empty or one per position. Non-unit (but non-zero) normals are normalized; zero normals are an error.
void validate_mesh(Mesh& mesh, const std::string& context);

}  // namespace lambert
