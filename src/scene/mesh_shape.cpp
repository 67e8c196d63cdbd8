#include "scene/mesh_shape.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include <glm/geometric.hpp>
#include <meshoptimizer.h>

namespace lambert {
namespace {

// Directed edges leaving each welded vertex, in compressed rows: edge a -> b of triangle t is
// stored at row a as (b, t).
struct OutEdges {
    std::vector<uint32_t> start;  // row a is [start[a], start[a + 1])
    std::vector<uint32_t> to;
    std::vector<uint32_t> triangle;
};

OutEdges out_edges(const std::vector<uint32_t>& tris, std::size_t vertex_count) {
    OutEdges e;
    e.start.assign(vertex_count + 1, 0);
    for (std::size_t i = 0; i < tris.size(); ++i) ++e.start[tris[i] + 1];
    std::partial_sum(e.start.begin(), e.start.end(), e.start.begin());
    e.to.resize(tris.size());
    e.triangle.resize(tris.size());
    std::vector<uint32_t> fill(e.start.begin(), e.start.end() - 1);
    for (std::size_t t = 0; t < tris.size() / 3; ++t)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = tris[3 * t + k], b = tris[3 * t + (k + 1) % 3];
            e.to[fill[a]] = b;
            e.triangle[fill[a]] = static_cast<uint32_t>(t);
            ++fill[a];
        }
    return e;
}

uint32_t count_in_row(const OutEdges& e, uint32_t a, uint32_t b) {
    uint32_t n = 0;
    for (uint32_t i = e.start[a]; i < e.start[a + 1]; ++i) n += e.to[i] == b ? 1u : 0u;
    return n;
}

uint32_t find_root(std::vector<uint32_t>& parent, uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
}

}  // namespace

MeshShape analyse_shape(const Mesh& mesh) {
    MeshShape shape;
    const std::size_t tri_count = mesh.indices.size() / 3;
    if (tri_count == 0 || tri_count > kShapeAnalysisMaxTriangles || mesh.positions.empty()) return shape;
    shape.analysed = true;

    // Weld: each index becomes the first vertex with an equal position, compared bitwise after
    // turning -0 into +0 (both give the same clip coordinates).
    std::vector<glm::vec3> keys(mesh.positions);
    for (glm::vec3& k : keys) k += glm::vec3(0.0f);  // -0 + 0 = +0; everything else unchanged
    std::vector<uint32_t> welded(mesh.indices.size());
    meshopt_generateShadowIndexBuffer(welded.data(), mesh.indices.data(), mesh.indices.size(), keys.data(),
                                      keys.size(), sizeof(glm::vec3), sizeof(glm::vec3));
    std::vector<uint32_t> tris;
    tris.reserve(welded.size());
    for (std::size_t t = 0; t < tri_count; ++t) {
        const uint32_t a = welded[3 * t], b = welded[3 * t + 1], c = welded[3 * t + 2];
        if (a == b || b == c || c == a) continue;
        tris.insert(tris.end(), {a, b, c});
    }
    if (tris.empty()) return shape;
    const OutEdges edges = out_edges(tris, mesh.positions.size());

    // Closed and consistently wound: every directed edge is unique and has exactly one twin.
    for (uint32_t a = 0; a < mesh.positions.size(); ++a)
        for (uint32_t i = edges.start[a]; i < edges.start[a + 1]; ++i) {
            const uint32_t b = edges.to[i];
            if (count_in_row(edges, a, b) != 1 || count_in_row(edges, b, a) != 1) return shape;
        }
    shape.closed = true;

    auto p = [&](uint32_t v) { return glm::dvec3(mesh.positions[v]); };
    constexpr double kTolerance = 1e-6;

    // Components, and each one's signed volume (divergence theorem, relative to its first
    // vertex to keep the sums small): positive when the front faces point outward.
    std::vector<uint32_t> parent(mesh.positions.size());
    std::iota(parent.begin(), parent.end(), 0u);
    for (std::size_t k = 0; k < tris.size(); k += 3) {
        const uint32_t r0 = find_root(parent, tris[k]);
        parent[find_root(parent, tris[k + 1])] = r0;
        parent[find_root(parent, tris[k + 2])] = r0;
    }
    std::vector<double> volume(mesh.positions.size(), 0.0);
    std::vector<double> radius(mesh.positions.size(), 0.0);  // from the first vertex
    for (std::size_t k = 0; k < tris.size(); k += 3) {
        const uint32_t r = find_root(parent, tris[k]);
        const glm::dvec3 o = p(r);
        const glm::dvec3 a = p(tris[k]) - o, b = p(tris[k + 1]) - o, c = p(tris[k + 2]) - o;
        volume[r] += glm::dot(a, glm::cross(b, c));
        radius[r] = std::max({radius[r], glm::length(a), glm::length(b), glm::length(c)});
    }
    for (uint32_t v = 0; v < mesh.positions.size(); ++v)
        if (parent[v] == v && radius[v] > 0.0) {
            ++shape.components;
            // Six times the volume against the radius cubed: flat (zero-volume) shells fail.
            if (!(volume[v] > kTolerance * radius[v] * radius[v] * radius[v])) return shape;
        }
    shape.outward = shape.components > 0;
    return shape;
}

}  // namespace lambert
