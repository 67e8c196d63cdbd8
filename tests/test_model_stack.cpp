// ModelStack: the lecture's push/pop matrix stack.
#include <cmath>
#include <cstring>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "math/model_stack.hpp"

namespace lambert {
namespace {

bool bitwise_equal(const glm::dmat4& a, const glm::dmat4& b) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (std::memcmp(&a[c][r], &b[c][r], sizeof(double)) != 0) return false;
    return true;
}

double max_abs_diff(const glm::dmat4& a, const glm::dmat4& b) {
    double m = 0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m = std::max(m, std::abs(a[c][r] - b[c][r]));
    return m;
}

TEST(ModelStack, StartsAtIdentityWithDepthZero) {
    ModelStack s;
    EXPECT_EQ(s.depth(), 0u);
    EXPECT_TRUE(bitwise_equal(s.top(), glm::dmat4(1.0)));
}

TEST(ModelStack, PushPopRestoresExactly) {
    ModelStack s;
    s.translate({1.25, -3.5, 7.0});
    s.rotate(0.7, {1.0, 2.0, 3.0});
    const glm::dmat4 saved = s.top();
    s.push();
    EXPECT_EQ(s.depth(), 1u);
    s.scale({3.0, 0.1, 1e-7});
    s.rotate(1.1, {0.0, 1.0, 0.0});
    s.translate({1e6, 0.0, 0.0});
    s.push();
    s.load_identity();
    s.pop();
    s.pop();
    EXPECT_EQ(s.depth(), 0u);
    EXPECT_TRUE(bitwise_equal(s.top(), saved));
}

TEST(ModelStack, PopOnEmptyIsAnErrorAndLeavesTheStackUsable) {
    ModelStack s;
    s.translate({1.0, 2.0, 3.0});
    const glm::dmat4 before = s.top();
    EXPECT_THROW(s.pop(), StackUnderflow);
    EXPECT_TRUE(bitwise_equal(s.top(), before));
    s.push();
    s.pop();
    EXPECT_THROW(s.pop(), StackUnderflow);
}

TEST(ModelStack, LastCallAppliesFirstToTheVertex) {
    // translate then scale: v -> T * S * v, so the scale acts on the vertex before the move.
    ModelStack s;
    s.translate({10.0, 0.0, 0.0});
    s.scale({2.0, 2.0, 2.0});
    const glm::dvec4 v = s.top() * glm::dvec4(1.0, 1.0, 1.0, 1.0);
    EXPECT_DOUBLE_EQ(v.x, 12.0);
    EXPECT_DOUBLE_EQ(v.y, 2.0);

    // rotate then translate: the point is moved first, then rotated about the origin.
    ModelStack r;
    r.rotate(std::numbers::pi / 2, {0.0, 0.0, 1.0});
    r.translate({1.0, 0.0, 0.0});
    const glm::dvec4 w = r.top() * glm::dvec4(0.0, 0.0, 0.0, 1.0);
    EXPECT_NEAR(w.x, 0.0, 1e-15);
    EXPECT_NEAR(w.y, 1.0, 1e-15);
}

TEST(ModelStack, MultiplyPostMultiplies) {
    ModelStack s;
    s.translate({0.0, 5.0, 0.0});
    const glm::dmat4 m = glm::scale(glm::dmat4(1.0), glm::dvec3(3.0, 1.0, 1.0));
    s.multiply(m);
    const glm::dvec4 v = s.top() * glm::dvec4(1.0, 0.0, 0.0, 1.0);
    EXPECT_DOUBLE_EQ(v.x, 3.0);
    EXPECT_DOUBLE_EQ(v.y, 5.0);
}

TEST(ModelStack, RotateNormalizesTheAxisAndRejectsAZeroAxis) {
    ModelStack a, b;
    a.rotate(0.3, {0.0, 0.0, 5.0});
    b.rotate(0.3, {0.0, 0.0, 1.0});
    EXPECT_LE(max_abs_diff(a.top(), b.top()), 1e-15);
    EXPECT_THROW(a.rotate(0.3, {0.0, 0.0, 0.0}), std::invalid_argument);
    EXPECT_THROW(a.rotate(0.3, {std::nan(""), 0.0, 1.0}), std::invalid_argument);
}

TEST(ModelStack, NormalStaysPerpendicularToTangentsUnderNonUniformScale) {
    ModelStack s;
    s.rotate(0.4, {1.0, 1.0, 0.0});
    s.scale({5.0, 0.2, 1.0});
    s.rotate(-0.9, {0.0, 1.0, 1.0});
    const glm::dmat3 a(s.top());
    const glm::dmat3 n = s.normal().matrix;
    // A surface with normal (1, 1, 1)/sqrt3 has tangents t1, t2 perpendicular to it.
    const glm::dvec3 normal = glm::normalize(glm::dvec3(1.0, 1.0, 1.0));
    const glm::dvec3 t1 = glm::normalize(glm::dvec3(1.0, -1.0, 0.0));
    const glm::dvec3 t2 = glm::cross(normal, t1);
    const glm::dvec3 nw = glm::normalize(n * normal);
    EXPECT_NEAR(glm::dot(nw, glm::normalize(a * t1)), 0.0, 1e-14);
    EXPECT_NEAR(glm::dot(nw, glm::normalize(a * t2)), 0.0, 1e-14);
    // ...which the model matrix itself gets wrong (the lecture's point):
    const glm::dvec3 wrong = glm::normalize(a * normal);
    EXPECT_GT(std::abs(glm::dot(wrong, glm::normalize(a * t1))), 0.1);
}

TEST(ModelStack, MirroredTransformKeepsNormalsOutward) {
    // A unit sphere mirrored in x and scaled: the normal at a surface point must point away
    // from the centre, i.e. have a positive dot product with the transformed position.
    ModelStack s;
    s.scale({-2.0, 0.5, 1.0});
    const NormalMatrix nm = s.normal();
    EXPECT_TRUE(nm.mirrored);
    EXPECT_LT(nm.det, 0.0);
    for (const glm::dvec3 p : {glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0.6, 0.0, 0.8),
                               glm::dvec3(-0.48, 0.6, 0.64)}) {
        const glm::dvec3 world_p = glm::dmat3(s.top()) * p;
        const glm::dvec3 world_n = nm.matrix * p;  // the sphere's normal at p is p
        EXPECT_GT(glm::dot(world_n, world_p), 0.0) << "p = " << p.x << "," << p.y << "," << p.z;
    }
}

TEST(ModelStack, SingularScaleGivesTheFlattenedPlaneNormal) {
    ModelStack s;
    s.rotate(0.5, {0.0, 1.0, 0.0});
    s.scale({1.0, 0.0, 1.0});  // flatten y
    const NormalMatrix nm = s.normal();
    EXPECT_EQ(nm.cls, TransformClass::Singular);
    // Every normal with a y component maps to the plane's normal, the world y axis; none is NaN.
    for (const glm::dvec3 n : {glm::dvec3(0, 1, 0), glm::dvec3(0.3, 0.9, 0.1), glm::dvec3(0, -1, 0)}) {
        const glm::dvec3 w = nm.matrix * n;
        ASSERT_TRUE(std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z));
        const glm::dvec3 u = glm::normalize(w);
        EXPECT_NEAR(std::abs(u.y), 1.0, 1e-15);
        EXPECT_EQ(u.y > 0, n.y > 0);
    }
}

}  // namespace
}  // namespace lambert
