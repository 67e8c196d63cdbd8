#include "scene/mesh_tools.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "scene/input_error.hpp"

namespace lambert {

namespace {

// 2D cross product of (b - a) and (c - a): positive when a, b, c turn counter-clockwise.
double turn(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    const glm::dvec2 u = b - a, v = c - a;
    return u.x * v.y - u.y * v.x;
}

// True when p lies inside or on the boundary of the counter-clockwise triangle (a, b, c).
bool in_triangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return turn(a, b, p) >= 0.0 && turn(b, c, p) >= 0.0 && turn(c, a, p) >= 0.0;
}

// Projects the polygon into its best-fit plane so that it runs counter-clockwise there.
// Returns false when the polygon has no area at all (no plane to project into).
bool project_polygon(std::span<const glm::dvec3> polygon, std::vector<glm::dvec2>& out) {
    glm::dvec3 centre(0.0);
    for (const auto& p : polygon) centre += p;
    centre /= static_cast<double>(polygon.size());
    glm::dvec3 normal(0.0);  // Newell's method: robust for non-planar and concave polygons
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec3 a = polygon[i] - centre, b = polygon[(i + 1) % polygon.size()] - centre;
        normal += glm::cross(a, b);
    }
    const double len = glm::length(normal);
    if (!(len > 0.0) || !std::isfinite(len)) return false;
    normal /= len;
    // u: any unit vector perpendicular to the normal; v = normal x u, so (u, v, normal) is
    // right-handed and counter-clockwise about the normal stays counter-clockwise in (u, v).
    const glm::dvec3 helper = std::abs(normal.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(helper, normal));
    const glm::dvec3 v = glm::cross(normal, u);
    out.clear();
    out.reserve(polygon.size());
    for (const auto& p : polygon) out.emplace_back(glm::dot(p - centre, u), glm::dot(p - centre, v));
    return true;
}

}  // namespace

glm::dvec3 area_normal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    return glm::cross(b - a, c - a);
}

std::vector<uint32_t> strip_to_list(std::span<const uint32_t> strip) {
    std::vector<uint32_t> out;
    if (strip.size() < 3) return out;
    out.reserve((strip.size() - 2) * 3);
    for (std::size_t i = 0; i + 2 < strip.size(); ++i) {
        // The glTF specification's order: (v[i], v[i+1+i%2], v[i+2-i%2]).
        const std::size_t odd = i % 2;
        out.insert(out.end(), {strip[i], strip[i + 1 + odd], strip[i + 2 - odd]});
    }
    return out;
}

std::vector<uint32_t> fan_to_list(std::span<const uint32_t> fan) {
    std::vector<uint32_t> out;
    if (fan.size() < 3) return out;
    out.reserve((fan.size() - 2) * 3);
    for (std::size_t i = 1; i + 1 < fan.size(); ++i) out.insert(out.end(), {fan[0], fan[i], fan[i + 1]});
    return out;
}

void drop_degenerate(std::vector<uint32_t>& triangles, std::span<const glm::vec3> positions) {
    std::size_t kept = 0;
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
        const uint32_t a = triangles[t], b = triangles[t + 1], c = triangles[t + 2];
        if (a == b || b == c || c == a) continue;
        const glm::vec3 &pa = positions[a], &pb = positions[b], &pc = positions[c];
        if (pa == pb || pb == pc || pc == pa) continue;
        triangles[kept++] = a;
        triangles[kept++] = b;
        triangles[kept++] = c;
    }
    triangles.resize(kept);
}

std::vector<uint32_t> triangulate_polygon(std::span<const glm::dvec3> polygon) {
    const std::size_t n = polygon.size();
    std::vector<uint32_t> out;
    if (n < 3) return out;
    out.reserve((n - 2) * 3);
    std::vector<glm::dvec2> pts;
    if (n == 3 || !project_polygon(polygon, pts)) {
        // A triangle, or a polygon without area: any fan has the right count and covers nothing.
        for (uint32_t i = 1; i + 1 < n; ++i) out.insert(out.end(), {0u, i, i + 1});
        return out;
    }
    std::vector<uint32_t> ring(n);  // remaining vertices, in polygon order
    for (uint32_t i = 0; i < n; ++i) ring[i] = i;
    std::size_t cursor = 0, misses = 0;
    while (ring.size() > 3) {
        const std::size_t m = ring.size();
        if (misses >= m) {
            // A whole lap without an ear (self-intersecting or numerically degenerate input):
            // clip the most convex corner anyway, so the count stays n - 2 and the loop ends.
            double best = -std::numeric_limits<double>::infinity();
            for (std::size_t k = 0; k < m; ++k) {
                const double t = turn(pts[ring[(k + m - 1) % m]], pts[ring[k]], pts[ring[(k + 1) % m]]);
                if (t > best) {
                    best = t;
                    cursor = k;
                }
            }
        }
        const std::size_t ip = (cursor + m - 1) % m, in = (cursor + 1) % m;
        const uint32_t a = ring[ip], b = ring[cursor], c = ring[in];
        bool ear = turn(pts[a], pts[b], pts[c]) > 0.0;  // convex corner
        for (std::size_t k = 0; ear && k < m; ++k) {
            const uint32_t q = ring[k];
            if (q == a || q == b || q == c) continue;
            const glm::dvec2& p = pts[q];
            if (p == pts[a] || p == pts[b] || p == pts[c]) continue;  // repeated vertex
            if (in_triangle(p, pts[a], pts[b], pts[c])) ear = false;
        }
        if (ear || misses >= m) {
            out.insert(out.end(), {a, b, c});
            ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(cursor));
            if (cursor >= ring.size()) cursor = 0;
            // Step back so the new corner at the previous vertex is tried next.
            cursor = (cursor + ring.size() - 1) % ring.size();
            misses = 0;
        } else {
            cursor = in;
            ++misses;
        }
    }
    out.insert(out.end(), {ring[0], ring[1], ring[2]});
    return out;
}

std::vector<glm::vec3> smooth_normals(std::span<const glm::vec3> positions, std::span<const uint32_t> triangles) {
    std::vector<glm::dvec3> sum(positions.size(), glm::dvec3(0.0));
    std::vector<glm::dvec3> first(positions.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
        const uint32_t i[3] = {triangles[t], triangles[t + 1], triangles[t + 2]};
        const glm::dvec3 n = area_normal(positions[i[0]], positions[i[1]], positions[i[2]]);
        const double len = glm::length(n);
        for (const uint32_t v : i) {
            sum[v] += n;  // length is twice the area: area weighting for free
            if (len > 0.0 && first[v] == glm::dvec3(0.0)) first[v] = n / len;
        }
    }
    std::vector<glm::vec3> out(positions.size());
    for (std::size_t v = 0; v < positions.size(); ++v) {
        const double len = glm::length(sum[v]);
        if (len > 0.0 && std::isfinite(len)) out[v] = glm::vec3(sum[v] / len);
        else if (first[v] != glm::dvec3(0.0)) out[v] = glm::vec3(first[v]);
        else out[v] = glm::vec3(0, 0, 1);
    }
    return out;
}

std::vector<glm::vec3> crease_normals(std::span<const glm::vec3> positions, std::span<const uint32_t> triangles,
                                      double crease_degrees) {
    const std::size_t n = triangles.size() / 3;
    std::vector<glm::dvec3> area(n), unit(n, glm::dvec3(0.0));
    for (std::size_t t = 0; t < n; ++t) {
        area[t] = area_normal(positions[triangles[3 * t]], positions[triangles[3 * t + 1]], positions[triangles[3 * t + 2]]);
        const double len = glm::length(area[t]);
        if (len > 0.0 && std::isfinite(len)) unit[t] = area[t] / len;
    }
    // The triangles around each vertex, in triangle order (compressed rows).
    std::vector<std::size_t> start(positions.size() + 1, 0);
    for (std::size_t k = 0; k < 3 * n; ++k) ++start[triangles[k] + 1];
    for (std::size_t v = 0; v < positions.size(); ++v) start[v + 1] += start[v];
    std::vector<std::size_t> around(3 * n), fill(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < 3 * n; ++k) around[fill[triangles[k]]++] = k / 3;

    const std::vector<glm::vec3> smooth = smooth_normals(positions, triangles);  // the fallback
    const double limit = std::cos(crease_degrees * 3.141592653589793 / 180.0) - 1e-12;
    std::vector<glm::vec3> out(3 * n);
    for (std::size_t k = 0; k < 3 * n; ++k) {
        const std::size_t own = k / 3;
        const uint32_t v = triangles[k];
        if (unit[own] == glm::dvec3(0.0)) {
            out[k] = smooth[v];
            continue;
        }
        glm::dvec3 sum(0.0);
        std::size_t last = SIZE_MAX;  // a triangle that uses v twice counts once
        for (std::size_t i = start[v]; i < start[v + 1]; ++i) {
            const std::size_t t = around[i];
            if (t == last) continue;
            last = t;
            if (t == own || glm::dot(unit[t], unit[own]) >= limit) sum += area[t];
        }
        const double len = glm::length(sum);
        out[k] = len > 0.0 && std::isfinite(len) ? glm::vec3(sum / len) : glm::vec3(unit[own]);
    }
    return out;
}

void make_flat(Mesh& mesh) {
    std::vector<glm::vec3> positions, normals, colors;
    positions.reserve(mesh.indices.size());
    normals.reserve(mesh.indices.size());
    const bool with_colors = !mesh.colors.empty();
    if (with_colors) colors.reserve(mesh.indices.size());
    std::vector<glm::vec2> uvs;
    const bool with_uvs = !mesh.uvs.empty();
    if (with_uvs) uvs.reserve(mesh.indices.size());
    std::vector<uint32_t> indices;
    indices.reserve(mesh.indices.size());
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::vec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]],
                        c = mesh.positions[mesh.indices[t + 2]];
        const glm::dvec3 n = area_normal(a, b, c);
        const double len = glm::length(n);
        const glm::vec3 unit = len > 0.0 && std::isfinite(len) ? glm::vec3(n / len) : glm::vec3(0, 0, 1);
        for (std::size_t k = 0; k < 3; ++k) {
            indices.push_back(static_cast<uint32_t>(positions.size()));
            positions.push_back(mesh.positions[mesh.indices[t + k]]);
            normals.push_back(unit);
            if (with_colors) colors.push_back(mesh.colors[mesh.indices[t + k]]);
            if (with_uvs) uvs.push_back(mesh.uvs[mesh.indices[t + k]]);
        }
    }
    mesh.positions = std::move(positions);
    mesh.normals = std::move(normals);
    mesh.colors = std::move(colors);
    mesh.uvs = std::move(uvs);
    mesh.indices = std::move(indices);
}

void validate_mesh(Mesh& mesh, const std::string& context) {
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3& p = mesh.positions[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw InputError(context + ": position " + std::to_string(i) + " is not finite (NaN or infinity)");
    }
    if (mesh.indices.size() % 3 != 0)
        throw InputError(context + ": " + std::to_string(mesh.indices.size()) +
                         " triangle indices is not a multiple of 3");
    for (std::size_t i = 0; i < mesh.indices.size(); ++i)
        if (mesh.indices[i] >= mesh.positions.size())
            // The value is not quoted: it may come from a buffer, whose bytes stay private.
            throw InputError(context + ": triangle index " + std::to_string(i) + " is out of range (" +
                             std::to_string(mesh.positions.size()) + " vertices)");
    if (!mesh.colors.empty() && mesh.colors.size() != mesh.positions.size())
        throw InputError(context + ": " + std::to_string(mesh.colors.size()) + " vertex colours for " +
                         std::to_string(mesh.positions.size()) + " positions");
    if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size())
        throw InputError(context + ": " + std::to_string(mesh.uvs.size()) + " texture coordinates for " +
                         std::to_string(mesh.positions.size()) + " positions");
    if (mesh.normals.empty()) return;
    if (mesh.normals.size() != mesh.positions.size())
        throw InputError(context + ": " + std::to_string(mesh.normals.size()) + " normals for " +
                         std::to_string(mesh.positions.size()) + " positions");
    for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
        glm::vec3& n = mesh.normals[i];
        const double len = glm::length(glm::dvec3(n));
        if (!std::isfinite(len) || !(len > 1e-20))
            throw InputError(context + ": normal " + std::to_string(i) + " is " +
                             (std::isfinite(len) ? "zero-length" : "not finite (NaN or infinity)"));
        n = glm::vec3(glm::dvec3(n) / len);
    }
}

}  // namespace lambert
