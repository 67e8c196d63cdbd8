#include "scene/procedural.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "io/huge_pages.hpp"

namespace lambert {

Mesh make_sphere(uint32_t segments, uint32_t rings) {
    if (segments < 3 || rings < 2) throw std::invalid_argument("sphere needs segments >= 3 and rings >= 2");
    Mesh m;
    m.name = "sphere";
    const double pi = std::numbers::pi;
    const std::size_t row = std::size_t(segments) + 1;
    reserve_huge(m.positions, row * (std::size_t(rings) + 1));
    reserve_huge(m.normals, row * (std::size_t(rings) + 1));
    reserve_huge(m.indices, std::size_t(segments) * (2 * std::size_t(rings) - 2) * 3);
    // The angle around the axis depends on the column only: its sine and cosine once per column
    // (the same expressions as per vertex, so the same values).
    std::vector<double> sin_phi(row), cos_phi(row);
    for (uint32_t s = 0; s <= segments; ++s) {
        const double phi = 2.0 * pi * (s % segments) / segments;
        sin_phi[s] = std::sin(phi);
        cos_phi[s] = std::cos(phi);
    }
    for (uint32_t r = 0; r <= rings; ++r) {
        const double theta = pi * r / rings;  // from +Y down to -Y
        // Exact poles and an exact seam (the last column repeats the first one's position), so
        // that the mesh is closed when its vertices are welded by position (scene/mesh_shape.hpp):
        // sin(pi) and sin(2 pi) are not 0 in floating point.
        const bool pole = r == 0 || r == rings;
        const double sin_theta = pole ? 0.0 : std::sin(theta);
        const double cos_theta = r == 0 ? 1.0 : r == rings ? -1.0 : std::cos(theta);
        for (uint32_t s = 0; s <= segments; ++s) {
            const glm::dvec3 p(sin_theta * sin_phi[s], cos_theta, sin_theta * cos_phi[s]);
            m.positions.emplace_back(p);
            m.normals.emplace_back(p);
        }
    }
    const auto row32 = static_cast<uint32_t>(row);
    for (uint32_t r = 0; r < rings; ++r)
        for (uint32_t s = 0; s < segments; ++s) {
            const uint32_t a = r * row32 + s, b = a + row32, c = b + 1, d = a + 1;
            // Counter-clockwise seen from outside. The pole rows would give zero-area
            // triangles; skip those.
            if (r != 0) m.indices.insert(m.indices.end(), {a, b, d});
            if (r != rings - 1) m.indices.insert(m.indices.end(), {d, b, c});
        }
    return m;
}

Mesh make_cube() {
    Mesh m;
    m.name = "cube";
    // For each face: normal n and two in-plane axes u, v with u x v = n.
    const glm::vec3 faces[6][3] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    for (const auto& f : faces) {
        const auto base = static_cast<uint32_t>(m.positions.size());
        const glm::vec3 n = f[0], u = f[1], v = f[2];
        for (const glm::vec2 uv : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
            m.positions.push_back(n + uv.x * u + uv.y * v);
            m.normals.push_back(n);
        }
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return m;
}

Mesh make_quad() {
    Mesh m;
    m.name = "quad";
    m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    m.normals.assign(4, glm::vec3(0, 0, 1));
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

Mesh make_plane() {
    Mesh m;
    m.name = "plane";
    m.positions = {{-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, {-1, 0, -1}};
    m.normals.assign(4, glm::vec3(0, 1, 0));
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

Mesh make_cylinder(uint32_t segments) {
    if (segments < 3) throw std::invalid_argument("cylinder needs segments >= 3");
    Mesh m;
    m.name = "cylinder";
    const double pi = std::numbers::pi;
    // Side: two rings of vertices with radial normals.
    for (uint32_t s = 0; s <= segments; ++s) {
        const double phi = 2.0 * pi * (s % segments) / segments;  // exact seam
        const glm::vec3 n(float(std::sin(phi)), 0.0f, float(std::cos(phi)));
        m.positions.push_back(n + glm::vec3(0, 1, 0));
        m.normals.push_back(n);
        m.positions.push_back(n - glm::vec3(0, 1, 0));
        m.normals.push_back(n);
    }
    for (uint32_t s = 0; s < segments; ++s) {
        const uint32_t top = 2 * s, bottom = top + 1, next_top = top + 2, next_bottom = top + 3;
        m.indices.insert(m.indices.end(), {top, bottom, next_bottom, top, next_bottom, next_top});
    }
    // Caps: a centre vertex and a ring each, flat normals.
    for (const float y : {1.0f, -1.0f}) {
        const auto centre = static_cast<uint32_t>(m.positions.size());
        m.positions.emplace_back(0.0f, y, 0.0f);
        m.normals.emplace_back(0.0f, y, 0.0f);
        for (uint32_t s = 0; s <= segments; ++s) {
            const double phi = 2.0 * pi * (s % segments) / segments;  // exact seam
            m.positions.emplace_back(float(std::sin(phi)), y, float(std::cos(phi)));
            m.normals.emplace_back(0.0f, y, 0.0f);
        }
        for (uint32_t s = 0; s < segments; ++s) {
            const uint32_t a = centre + 1 + s, b = a + 1;
            if (y > 0) m.indices.insert(m.indices.end(), {centre, a, b});  // CCW seen from +Y
            else m.indices.insert(m.indices.end(), {centre, b, a});
        }
    }
    return m;
}

Mesh make_torus(double major, double minor, uint32_t segments, uint32_t rings) {
    if (segments < 3 || rings < 3) throw std::invalid_argument("torus needs segments >= 3 and rings >= 3");
    if (!(minor > 0.0) || !(major > minor)) throw std::invalid_argument("torus needs 0 < minor < major");
    Mesh m;
    m.name = "torus";
    const double pi = std::numbers::pi;
    for (uint32_t s = 0; s <= segments; ++s) {
        // The last row and column repeat the first ones exactly (closed when welded by position).
        const double phi = 2.0 * pi * (s % segments) / segments;  // around the Y axis
        const glm::dvec3 radial(std::sin(phi), 0.0, std::cos(phi));
        for (uint32_t r = 0; r <= rings; ++r) {
            const double theta = 2.0 * pi * (r % rings) / rings;  // around the tube, 0 = outermost
            const glm::dvec3 n = std::cos(theta) * radial + std::sin(theta) * glm::dvec3(0.0, 1.0, 0.0);
            m.positions.emplace_back(major * radial + minor * n);
            m.normals.emplace_back(n);
        }
    }
    const uint32_t row = rings + 1;
    for (uint32_t s = 0; s < segments; ++s)
        for (uint32_t r = 0; r < rings; ++r) {
            const uint32_t a = s * row + r, b = a + row, c = b + 1, d = a + 1;
            m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
        }
    return m;
}

}  // namespace lambert
