#include "math/normal_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace lambert {

const char* to_string(TransformClass c) {
    switch (c) {
        case TransformClass::Rigid: return "rigid";
        case TransformClass::Uniform: return "uniform";
        case TransformClass::General: return "general";
        case TransformClass::Singular: return "singular";
    }
    return "?";
}

namespace {

double max_abs_entry(const glm::dmat3& m) {
    double r = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int i = 0; i < 3; ++i) r = std::max(r, std::abs(m[c][i]));
    return r;
}

// Multiply by 2^e: exact in binary floating point (barring overflow/underflow, avoided here).
glm::dmat3 scale_pow2(const glm::dmat3& m, int e) {
    glm::dmat3 r;
    for (int c = 0; c < 3; ++c)
        for (int i = 0; i < 3; ++i) r[c][i] = std::ldexp(m[c][i], e);
    return r;
}

// `a` is the input scaled by 2^-e (see normal_matrix); `det` is det(a).
TransformClass classify(const glm::dmat3& a, double det, int e) {
    const double n0 = glm::length(a[0]), n1 = glm::length(a[1]), n2 = glm::length(a[2]);
    // det / (|a0||a1||a2|) is 1 for orthogonal columns and 0 for dependent ones, at any scale.
    const double volume_ratio = (n0 > 0 && n1 > 0 && n2 > 0) ? std::abs(det) / (n0 * n1 * n2) : 0.0;
    if (!(volume_ratio > 1e-12)) return TransformClass::Singular;

    const glm::dmat3 g = glm::transpose(a) * a;  // Gram matrix of the columns
    const double s2 = (g[0][0] + g[1][1] + g[2][2]) / 3.0;
    double dev = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int i = 0; i < 3; ++i) dev = std::max(dev, std::abs(g[c][i] - (c == i ? s2 : 0.0)));
    if (dev > kSimilarityTolerance * s2) return TransformClass::General;
    const double scale2 = std::ldexp(s2, 2 * e);  // squared scale factor of the input itself
    return std::abs(scale2 - 1.0) <= kSimilarityTolerance ? TransformClass::Rigid : TransformClass::Uniform;
}

}  // namespace

glm::dmat3 cofactor(const glm::dmat3& a) {
    return glm::dmat3(glm::cross(a[1], a[2]), glm::cross(a[2], a[0]), glm::cross(a[0], a[1]));
}

NormalMatrix normal_matrix(const glm::dmat3& a_in) {
    NormalMatrix out;
    const double amax = max_abs_entry(a_in);
    if (!(amax > 0.0) || !std::isfinite(amax)) {
        // All-zero (rank 0) or non-finite input: there is no normal to give.
        out.matrix = glm::dmat3(0.0);
        out.det = std::isfinite(amax) ? 0.0 : std::nan("");
        out.cls = TransformClass::Singular;
        return out;
    }
    int e = 0;
    std::frexp(amax, &e);
    const glm::dmat3 a = scale_pow2(a_in, -e);  // largest entry now in [0.5, 1): no over/underflow below

    const glm::dmat3 cof = cofactor(a);
    const double det_scaled = glm::dot(a[0], cof[0]);  // a0 . (a1 x a2)
    out.det = std::ldexp(det_scaled, 3 * e);
    out.cls = classify(a, det_scaled, e);
    // For a singular A the sign of det is rounding noise: keep the cofactor's own orientation
    // (the limit from positive scales) and do not flip the front face.
    out.mirrored = out.cls != TransformClass::Singular && det_scaled < 0.0;

    // With A's largest entry in [0.5, 1), a rank <= 1 matrix leaves only rounding noise in
    // cof(A) (products of two entries, ~1e-16); rescaling that noise to 1 would invent a normal.
    const double cmax = max_abs_entry(cof);
    if (!(cmax > 64.0 * std::numeric_limits<double>::epsilon())) {  // rank <= 1: no plane is left
        out.matrix = glm::dmat3(0.0);
        out.cls = TransformClass::Singular;
        out.mirrored = false;
        return out;
    }
    out.matrix = cof * ((out.mirrored ? -1.0 : 1.0) / cmax);
    return out;
}

}  // namespace lambert
