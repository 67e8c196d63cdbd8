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
    // Each row sorted by target vertex, so that a lookup is a binary search (a fan's centre
    // can have thousands of edges: a linear scan per edge would be quadratic in that).
    std::vector<std::pair<uint32_t, uint32_t>> row;
    for (std::size_t a = 0; a < vertex_count; ++a) {
        row.clear();
        for (uint32_t i = e.start[a]; i < e.start[a + 1]; ++i) row.emplace_back(e.to[i], e.triangle[i]);
        std::sort(row.begin(), row.end());
        for (std::size_t j = 0; j < row.size(); ++j) {
            e.to[e.start[a] + j] = row[j].first;
            e.triangle[e.start[a] + j] = row[j].second;
        }
    }
    return e;
}

// The edges a -> b in row a: [first, last) of a sorted row.
std::pair<uint32_t, uint32_t> find_in_row(const OutEdges& e, uint32_t a, uint32_t b) {
    const auto begin = e.to.begin() + e.start[a], end = e.to.begin() + e.start[a + 1];
    const auto [lo, hi] = std::equal_range(begin, end, b);
    return {static_cast<uint32_t>(lo - e.to.begin()), static_cast<uint32_t>(hi - e.to.begin())};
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
    // Triangles joined across twin edges form the components: shells that merely touch at a
    // vertex stay apart, so an inside-out shell cannot hide behind an outward one's volume.
    const std::size_t tri_n = tris.size() / 3;
    std::vector<uint32_t> parent(tri_n);
    std::iota(parent.begin(), parent.end(), 0u);
    for (uint32_t a = 0; a < mesh.positions.size(); ++a)
        for (uint32_t i = edges.start[a]; i < edges.start[a + 1]; ++i) {
            const uint32_t b = edges.to[i];
            const auto [same_lo, same_hi] = find_in_row(edges, a, b);
            const auto [twin_lo, twin_hi] = find_in_row(edges, b, a);
            if (same_hi - same_lo != 1 || twin_hi - twin_lo != 1) return shape;
            parent[find_root(parent, edges.triangle[i])] = find_root(parent, edges.triangle[twin_lo]);
        }
    shape.closed = true;

    auto p = [&](uint32_t v) { return glm::dvec3(mesh.positions[v]); };
    constexpr double kTolerance = 1e-6;

    // Each component's signed volume (divergence theorem, relative to a vertex of its root
    // triangle to keep the sums small): positive when the front faces point outward.
    std::vector<double> volume(tri_n, 0.0);
    std::vector<double> radius(tri_n, 0.0);
    for (uint32_t t = 0; t < tri_n; ++t) {
        const uint32_t r = find_root(parent, t);
        const glm::dvec3 o = p(tris[3 * std::size_t(r)]);
        const glm::dvec3 a = p(tris[3 * std::size_t(t)]) - o, b = p(tris[3 * std::size_t(t) + 1]) - o,
                         c = p(tris[3 * std::size_t(t) + 2]) - o;
        volume[r] += glm::dot(a, glm::cross(b, c));
        radius[r] = std::max({radius[r], glm::length(a), glm::length(b), glm::length(c)});
    }
    for (uint32_t t = 0; t < tri_n; ++t)
        if (parent[t] == t) {
            ++shape.components;
            // Six times the volume against the radius cubed: flat (zero-volume) shells fail.
            if (!(volume[t] > kTolerance * radius[t] * radius[t] * radius[t])) return shape;
        }
    shape.outward = shape.components > 0;
    return shape;
}

}  // namespace lambert
