// The normal matrix: how surface normals follow a model matrix.
//
// For a model matrix whose upper-left 3x3 is A, tangents map by A and normals by A^-T (the
// lecture's M2 = (M1^T)^-1). The shader renormalizes, so any positive multiple of A^-T will do.
// lambert uses the cofactor matrix cof(A) = det(A) * A^-T (columns a1 x a2, a2 x a0, a0 x a1):
// no division, so it stays finite at any scale and is still the flattened plane's normal when
// det(A) = 0 (rank 2). It is computed in double from A prescaled by a power of two (exact),
// then scaled so that its largest entry is 1, and multiplied by sign(det A) so normals point
// outward for mirrored transforms; the caller flips the front face when `mirrored`.
#pragma once

#include <glm/mat3x3.hpp>

namespace lambert {

// What a transform does to shape, which decides what the shader needs for normals.
enum class TransformClass {
    Rigid,    // rotation (and/or mirror) only: A^T A = I
    Uniform,  // rotation times a uniform scale: A^T A = s^2 I; mat3(model) + renormalize is exact
    General,  // non-uniform scale or shear: needs the normal matrix
    Singular  // rank < 3 (an axis scaled to 0): normals of what is left; rank <= 1 has none
};

const char* to_string(TransformClass c);

struct NormalMatrix {
    glm::dmat3 matrix{1.0};  // sign(det) * cof(A), largest |entry| = 1; zero when rank(A) <= 1
    double det = 1.0;        // det(A), computed from the prescaled A and scaled back
    TransformClass cls = TransformClass::Rigid;
    bool mirrored = false;   // det(A) < 0 (never for Singular): the caller must flip the front face
};

// Relative tolerance used to call a transform Rigid/Uniform (A^T A vs s^2 I, per entry).
inline constexpr double kSimilarityTolerance = 1e-9;

NormalMatrix normal_matrix(const glm::dmat3& a);

// cof(A) exactly as defined above, without prescaling or sign: for tests and the stability suite.
glm::dmat3 cofactor(const glm::dmat3& a);

}  // namespace lambert
