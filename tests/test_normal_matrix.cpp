// The normal matrix: cofactor form, prescaling, sign, and classification.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "math/normal_matrix.hpp"

namespace lambert {
namespace {

glm::dmat3 rotation(double angle, glm::dvec3 axis) {
    return glm::dmat3(glm::rotate(glm::dmat4(1.0), angle, glm::normalize(axis)));
}

double max_abs_entry(const glm::dmat3& m) {
    double r = 0;
    for (int c = 0; c < 3; ++c)
        for (int i = 0; i < 3; ++i) r = std::max(r, std::abs(m[c][i]));
    return r;
}

// The angle between a * v and b * v over a few directions, in radians.
double max_direction_error(const glm::dmat3& a, const glm::dmat3& b) {
    double worst = 0;
    for (const glm::dvec3 v : {glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1), glm::dvec3(0.5, -0.7, 0.2)}) {
        const glm::dvec3 x = glm::normalize(a * v), y = glm::normalize(b * v);
        worst = std::max(worst, std::atan2(glm::length(glm::cross(x, y)), glm::dot(x, y)));
    }
    return worst;
}

TEST(NormalMatrix, IsAPositiveMultipleOfTheInverseTranspose) {
    const glm::dmat3 a = rotation(0.3, {1, 2, 3}) * glm::dmat3(glm::dvec3(3, 0, 0), glm::dvec3(0, 0.5, 0), glm::dvec3(0, 0, 2)) *
                         rotation(-1.2, {0, 1, 0});
    const NormalMatrix nm = normal_matrix(a);
    EXPECT_EQ(nm.cls, TransformClass::General);
    EXPECT_FALSE(nm.mirrored);
    EXPECT_NEAR(nm.det, 3.0, 1e-12);
    EXPECT_LE(max_direction_error(nm.matrix, glm::transpose(glm::inverse(a))), 1e-15);
    EXPECT_DOUBLE_EQ(max_abs_entry(nm.matrix), 1.0);
}

TEST(NormalMatrix, CofactorIsDetTimesInverseTranspose) {
    const glm::dmat3 a(glm::dvec3(1, 2, 0), glm::dvec3(0, 1, 4), glm::dvec3(5, 6, 0));
    const glm::dmat3 expect = glm::determinant(a) * glm::transpose(glm::inverse(a));
    const glm::dmat3 cof = cofactor(a);
    for (int c = 0; c < 3; ++c)
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(cof[c][i], expect[c][i], 1e-12);
}

TEST(NormalMatrix, Classification) {
    const glm::dmat3 r = rotation(0.8, {1, 1, 0});
    EXPECT_EQ(normal_matrix(glm::dmat3(1.0)).cls, TransformClass::Rigid);
    EXPECT_EQ(normal_matrix(r).cls, TransformClass::Rigid);
    EXPECT_EQ(normal_matrix(r * 3.0).cls, TransformClass::Uniform);
    EXPECT_EQ(normal_matrix(r * 1e-20).cls, TransformClass::Uniform);
    EXPECT_EQ(normal_matrix(r * glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 2, 0), glm::dvec3(0, 0, 1))).cls,
              TransformClass::General);
    glm::dmat3 shear(1.0);
    shear[1][0] = 0.5;
    EXPECT_EQ(normal_matrix(shear).cls, TransformClass::General);
    EXPECT_EQ(normal_matrix(glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 0), glm::dvec3(0, 0, 1))).cls,
              TransformClass::Singular);
    EXPECT_EQ(normal_matrix(glm::dmat3(0.0)).cls, TransformClass::Singular);
    // Mirrors are still similarities: mat3(model) is exact for them.
    const NormalMatrix m = normal_matrix(r * glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)));
    EXPECT_EQ(m.cls, TransformClass::Rigid);
    EXPECT_TRUE(m.mirrored);
}

TEST(NormalMatrix, MirroredFlipsTheSignSoNormalsMatchTheInverseTranspose) {
    const glm::dmat3 a = rotation(0.4, {0, 0, 1}) * glm::dmat3(glm::dvec3(-2, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 0.5));
    const NormalMatrix nm = normal_matrix(a);
    EXPECT_TRUE(nm.mirrored);
    // Same direction as A^-T (not its negation): outward stays outward.
    EXPECT_LE(max_direction_error(nm.matrix, glm::transpose(glm::inverse(a))), 1e-15);
}

TEST(NormalMatrix, ExtremeMagnitudesStayFiniteAndExact) {
    const glm::dmat3 r = rotation(1.0, {3, -1, 2});
    for (const double mag : {1e-300, 1e-150, 1e-30, 1.0, 1e30, 1e150, 1e300}) {
        const glm::dmat3 a = r * mag;
        const NormalMatrix nm = normal_matrix(a);
        ASSERT_TRUE(std::isfinite(max_abs_entry(nm.matrix))) << mag;
        EXPECT_DOUBLE_EQ(max_abs_entry(nm.matrix), 1.0) << mag;
        EXPECT_LE(max_direction_error(nm.matrix, r), 1e-15) << mag;  // A^-T of a rotation is itself
        EXPECT_EQ(nm.cls, mag == 1.0 ? TransformClass::Rigid : TransformClass::Uniform) << mag;
    }
}

TEST(NormalMatrix, RankOneAndNonFiniteGiveNoNormal) {
    const NormalMatrix r1 = normal_matrix(glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 0), glm::dvec3(0, 0, 0)));
    EXPECT_EQ(r1.cls, TransformClass::Singular);
    EXPECT_EQ(max_abs_entry(r1.matrix), 0.0);
    glm::dmat3 bad(1.0);
    bad[1][1] = std::numeric_limits<double>::infinity();
    const NormalMatrix nb = normal_matrix(bad);
    EXPECT_EQ(nb.cls, TransformClass::Singular);
    EXPECT_EQ(max_abs_entry(nb.matrix), 0.0);
}

}  // namespace
}  // namespace lambert
