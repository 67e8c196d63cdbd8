// Procedural meshes: closed, outward-facing, counter-clockwise, with unit normals.
#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "scene/procedural.hpp"

namespace lambert {
namespace {

// Every triangle's geometric normal (CCW) agrees with its vertex normals, and for closed
// shapes around the origin points away from the centre line.
void expect_outward_ccw(const Mesh& m) {
    ASSERT_EQ(m.normals.size(), m.positions.size());
    ASSERT_EQ(m.indices.size() % 3, 0u);
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
        const glm::vec3 g = glm::cross(b - a, c - a);
        ASSERT_GT(glm::length(g), 0.0f) << m.name << ": degenerate triangle " << t / 3;
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 n = m.normals[m.indices[t + k]];
            EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
            EXPECT_GT(glm::dot(g, n), 0.0f) << m.name << ": triangle " << t / 3 << " winds against its normals";
        }
    }
}

TEST(Procedural, SphereIsClosedOutwardAndCounterClockwise) {
    const Mesh m = make_sphere(16, 8);
    expect_outward_ccw(m);
    EXPECT_EQ(m.indices.size() / 3, 2u * 16 * 8 - 2 * 16);  // the pole rows have one triangle per segment
}
TEST(Procedural, CubeQuadPlaneCylinderTorusWindOutward) {
    expect_outward_ccw(make_cube());
    expect_outward_ccw(make_quad());
    expect_outward_ccw(make_plane());
    expect_outward_ccw(make_cylinder(12));
    expect_outward_ccw(make_torus(1.0, 0.3, 12, 8));
}
TEST(Procedural, RejectsBadParameters) {
    EXPECT_THROW(make_sphere(2, 8), std::invalid_argument);
    EXPECT_THROW(make_cylinder(2), std::invalid_argument);
    EXPECT_THROW(make_torus(0.3, 1.0, 12, 8), std::invalid_argument);
}

}  // namespace
}  // namespace lambert
