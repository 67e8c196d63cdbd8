#include "scene/mesh_lod.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <meshoptimizer.h>

#include "scene/mesh_tools.hpp"

namespace lambert {
namespace {

// Each triangle its own three vertices, in order, all three with the same normal: what
// make_flat (and an OBJ without normals) produces.
bool is_faceted(const Mesh& m) {
    if (m.normals.size() != m.positions.size() || m.indices.size() != m.positions.size()) return false;
    for (std::size_t i = 0; i < m.indices.size(); ++i)
        if (m.indices[i] != i) return false;
    for (std::size_t t = 0; t + 2 < m.normals.size(); t += 3)
        if (m.normals[t] != m.normals[t + 1] || m.normals[t] != m.normals[t + 2]) return false;
    return true;
}

// The mesh's indices with every vertex replaced by the first one whose attributes (positions
// only, for a faceted mesh) are bitwise equal (-0 and +0 alike), so that the simplifier sees the
// surface's topology rather than its split vertices.
std::vector<uint32_t> welded_indices(const Mesh& m, bool positions_only) {
    std::vector<glm::vec3> keys(m.positions);
    for (glm::vec3& k : keys) k += glm::vec3(0.0f);  // -0 + 0 = +0; everything else unchanged
    std::vector<meshopt_Stream> streams{{keys.data(), sizeof(glm::vec3), sizeof(glm::vec3)}};
    if (!positions_only) {
        if (!m.normals.empty()) streams.push_back({m.normals.data(), sizeof(glm::vec3), sizeof(glm::vec3)});
        if (!m.colors.empty()) streams.push_back({m.colors.data(), sizeof(glm::vec3), sizeof(glm::vec3)});
        if (!m.uvs.empty()) streams.push_back({m.uvs.data(), sizeof(glm::vec2), sizeof(glm::vec2)});
    }
    std::vector<uint32_t> welded(m.indices.size());
    meshopt_generateShadowIndexBufferMulti(welded.data(), m.indices.data(), m.indices.size(), m.positions.size(),
                                           streams.data(), streams.size());
    return welded;
}

// The mesh's object-space box as its 8 corners transformed by `model`, in double.
std::array<glm::dvec3, 8> world_corners(const glm::vec3& lo, const glm::vec3& hi, const glm::dmat4& model) {
    std::array<glm::dvec3, 8> c;
    for (int i = 0; i < 8; ++i) {
        const glm::dvec4 p((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z, 1.0);
        c[i] = glm::dvec3(model * p);
    }
    return c;
}

}  // namespace

double pixels_per_world_unit(const LodView& view, const std::array<glm::dvec3, 8>& corners) {
    const Camera& cam = view.camera;
    const double ty = std::tan(cam.fov_y_degrees * std::numbers::pi / 360.0);
    const double tx = ty * view.extent.aspect();
    const double f = view.extent.height / (2.0 * ty);
    const double k = std::sqrt(1.0 + tx * tx + ty * ty);
    if (!view.turntable) {
        const glm::dvec3 forward = glm::normalize(cam.target - cam.eye);
        double z_min = std::numeric_limits<double>::infinity();
        for (const glm::dvec3& c : corners) z_min = std::min(z_min, glm::dot(c - cam.eye, forward));
        return f * k / std::max(cam.z_near, z_min);
    }
    // The eye's circle about the axis through the target along `up`, against the corners'
    // bounding sphere, in (distance from the axis, height along it) coordinates.
    glm::dvec3 centre(0.0);
    for (const glm::dvec3& c : corners) centre += c / 8.0;
    double radius = 0.0;
    for (const glm::dvec3& c : corners) radius = std::max(radius, glm::length(c - centre));
    const glm::dvec3 axis = glm::normalize(cam.up);
    const auto polar = [&](glm::dvec3 p) {
        const glm::dvec3 v = p - cam.target;
        const double h = glm::dot(v, axis);
        return glm::dvec2(glm::length(v - h * axis), h);
    };
    const double d_min = std::max(0.0, glm::length(polar(cam.eye) - polar(centre)) - radius);
    return f * k * k / std::max(d_min, k * cam.z_near);
}

double largest_stretch(const glm::dmat4& model) {
    const glm::dmat3 a(model);
    const glm::dmat3 ata = glm::transpose(a) * a;
    double row_max = 0.0;
    for (int r = 0; r < 3; ++r) row_max = std::max(row_max, std::abs(ata[0][r]) + std::abs(ata[1][r]) + std::abs(ata[2][r]));
    return std::sqrt(row_max);
}

std::vector<LodMesh> simplify_for_lod(Scene& scene, double px, const LodView& view) {
    if (!(px > 0.0) || !std::isfinite(px)) throw std::invalid_argument("the level-of-detail error must be > 0 and finite");
    std::vector<LodMesh> out(scene.meshes.size());
    std::vector<glm::vec3> lo(scene.meshes.size()), hi(scene.meshes.size());
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
        const Mesh& m = scene.meshes[i];
        out[i].name = m.name;
        out[i].triangles_before = out[i].triangles_after = m.indices.size() / 3;
        out[i].allowed_error = std::numeric_limits<double>::infinity();
        if (m.positions.empty()) continue;
        lo[i] = hi[i] = m.positions.front();
        for (const glm::vec3& p : m.positions) {
            lo[i] = glm::min(lo[i], p);
            hi[i] = glm::max(hi[i], p);
        }
    }
    // The smallest error any draw allows: a mesh drawn near and far is simplified for the near one.
    for (const Draw& d : scene.draws) {
        if (d.mesh >= scene.meshes.size() || scene.meshes[d.mesh].positions.empty()) continue;
        LodMesh& o = out[d.mesh];
        o.drawn = true;
        ++o.draws;
        const double ppu = pixels_per_world_unit(view, world_corners(lo[d.mesh], hi[d.mesh], d.model));
        const double allowed = px / (ppu * largest_stretch(d.model));
        if (!(allowed >= o.allowed_error)) o.allowed_error = allowed;  // NaN (a degenerate view) allows nothing
    }
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
        Mesh& m = scene.meshes[i];
        LodMesh& o = out[i];
        if (!o.drawn || !(o.allowed_error > 0.0) || m.indices.size() < 3) {
            if (o.drawn && !(o.allowed_error > 0.0)) o.allowed_error = 0.0;
            continue;
        }
        const bool faceted = is_faceted(m);
        // The welded triangles over a compact vertex list of the vertices they use: a vertex no
        // triangle uses would otherwise count as a second vertex at its position (a seam) and
        // lock the simplifier there.
        std::vector<uint32_t> tris = welded_indices(m, faceted);
        std::vector<uint32_t> compact(m.positions.size(), UINT32_MAX), original;
        std::vector<glm::vec3> positions;
        for (uint32_t& v : tris) {
            if (compact[v] == UINT32_MAX) {
                compact[v] = uint32_t(original.size());
                original.push_back(v);
                positions.push_back(m.positions[v]);
            }
            v = compact[v];
        }
        const float scale = meshopt_simplifyScale(&positions[0].x, positions.size(), sizeof(glm::vec3));
        if (!(scale > 0.0f)) continue;  // every vertex at one point: nothing to simplify
        // Relative to the mesh's extent; 1 (the whole extent) already allows every collapse.
        const float relative = float(std::min(1.0, o.allowed_error / scale));
        std::vector<uint32_t> kept(tris.size());
        float result_error = 0.0f;
        const std::size_t count = meshopt_simplify(kept.data(), tris.data(), tris.size(), &positions[0].x,
                                                   positions.size(), sizeof(glm::vec3), 0, relative, 0, &result_error);
        // Nothing removed, or everything (a mesh smaller than the bound): the mesh stays exactly as
        // loaded (the renderer draws no mesh without triangles).
        if (count >= m.indices.size() || count == 0) continue;
        kept.resize(count);
        for (uint32_t& v : kept) v = original[v];
        o.triangles_after = count / 3;
        o.estimated_error = double(result_error) * scale;
        m.indices = std::move(kept);
        if (faceted) make_flat(m);  // the simplified triangles' own normals
    }
    return out;
}

}  // namespace lambert
