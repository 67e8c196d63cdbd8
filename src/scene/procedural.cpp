#include "scene/procedural.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace lambert {

Mesh make_sphere(uint32_t segments, uint32_t rings) {
    if (segments < 3 || rings < 2) throw std::invalid_argument("sphere needs segments >= 3 and rings >= 2");
    Mesh m;
    m.name = "sphere";
    const double pi = std::numbers::pi;
    for (uint32_t r = 0; r <= rings; ++r) {
        const double theta = pi * r / rings;  // from +Y down to -Y
        for (uint32_t s = 0; s <= segments; ++s) {
            const double phi = 2.0 * pi * s / segments;
            const glm::dvec3 p(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
            m.positions.emplace_back(p);
            m.normals.emplace_back(p);
        }
    }
    const uint32_t row = segments + 1;
    for (uint32_t r = 0; r < rings; ++r)
        for (uint32_t s = 0; s < segments; ++s) {
            const uint32_t a = r * row + s, b = a + row, c = b + 1, d = a + 1;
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

}  // namespace lambert
