// The numerical stability suite: how accurately ways of computing the normal matrix carry a
// float vertex normal through a model matrix, measured against a long double reference.
//
// Methods compared (all end in float, as on the GPU; the model matrix is built in double):
//   Mat3Model              mat3(model) in float: the common mistake (exact only for rigid and
//                          uniformly scaled transforms);
//   FloatInverseTranspose  glm::inverseTranspose(mat3(float model)), computed once in float;
//   ShaderInverse          transpose(inverse(mat3(model))) per vertex in float, as a shader would
//                          (emulated with glm's float inverse);
//   Lambert                lambert::normal_matrix(dmat3) (double cofactor, prescaled, sign of
//                          det), converted to float, applied to the float normal in float.
// The first three are renormalized with GLSL normalize() (NaN for a zero vector), Lambert with
// the twin of the shader's safe_normalize() (zero vector instead of NaN).
//
// Reference: sign(det A) * cof(A) * n in long double, from the double A and the float n (so
// only the method's own error is measured). For det(A) == 0 exactly: cof(A) * n.
// Angles are atan2(|a x b|, a . b) in long double.
//
// Everything is deterministic for a given seed (own splitmix64 generator, no <random>
// distributions, whose output differs between standard libraries).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace lambert::analysis {

// The float unit roundoff, 2^-24: the "epsilon" of the suite's float floor eps * kappa.
inline constexpr double kFloatEps = 0x1.0p-24;

enum class NormalMethod { Mat3Model, FloatInverseTranspose, ShaderInverse, Lambert };
inline constexpr NormalMethod kAllMethods[] = {NormalMethod::Mat3Model, NormalMethod::FloatInverseTranspose,
                                               NormalMethod::ShaderInverse, NormalMethod::Lambert};
const char* to_string(NormalMethod m);

// The float normal (not yet renormalized) that method `m` produces for the object-space float
// normal `n` under the double model 3x3 `a`.
glm::vec3 transform_normal(NormalMethod m, const glm::dmat3& a, const glm::vec3& n);
// The renormalization the method's shader applies: glsl_normalize, or safe_normalize for Lambert.
glm::vec3 shader_normalize(NormalMethod m, const glm::vec3& v);

// ---- CPU twins of GLSL, in float (x86-64 SSE float arithmetic, no FMA contraction) ----
// GLSL normalize(v) = v * inversesqrt(dot(v, v)): NaN/Inf for zero, tiny or non-finite v.
glm::vec3 glsl_normalize(const glm::vec3& v);
// Twin of safe_normalize() in shaders/lighting.glsl: unit vector along v, or exactly zero when
// dot(v, v) is not > 1e-30 (zero, tiny, NaN) or is infinite (|v| >~ 1.8e19 or an Inf entry).
// Never returns NaN/Inf. (The GPU's inversesqrt is approximate; the twin uses 1/sqrt.)
glm::vec3 safe_normalize(const glm::vec3& v);
// GLSL max(x, y): y if x < y, else x (so max(-0.0, 0.0) is -0.0, which compares equal to 0).
float glsl_max(float x, float y);
// One light's diffuse factor as lambert_shade() computes it: max(dot(l, n), 0.0).
float diffuse_factor(const glm::vec3& l, const glm::vec3& n);

// ---- the table ----
// One row of the stability table. Column meanings depend on `group`:
//   "normals":     max/p99 angular error (rad) over samples with a usable result; `nonfinite`
//                  results with NaN/Inf; `zero` results that are the zero vector; `flips`
//                  angle > pi/2 (-1: not applicable, the side is undefined); floor = eps*kappa.
//   "stack":       max_err = max |entry - expected|; flips = matrices not restored bitwise.
//   "translation": max/p99 of |float translation - exact| / distance(10 units); floor = eps.
//   "lighting":    max/p99 |result - expected| (diffuse factor, or |len - 1| for normalize);
//                  zero = exactly-zero results; flips = negative diffuse / reversed direction.
// max_err / p99_err are NaN when no sample gave a usable result (or there is no reference).
struct StabilityRow {
    std::string group;
    std::string name;
    std::string method;
    int samples = 0;
    double max_err = 0.0;
    double p99_err = 0.0;
    int nonfinite = 0;
    int zero = 0;
    int flips = 0;
    double floor = 0.0;  // the expected float floor for this row; 0 when none
    double ratio() const;  // max_err / floor (NaN when floor is 0 or max_err is NaN)
};

// The normal-transform cases. Model 3x3: A = m * R1 * diag(sign * (1, s, kappa)) * R2, R1 and R2
// uniform random rotations (fresh per sample), s log-uniform in [1, kappa], m the magnitude.
enum class CaseKind {
    General,       // as above
    Rank2Exact,    // A = R1 * diag(1, s, 0): a zero column, det(A) == 0 exactly
    Rank2Rounded,  // A = R1 * diag(1, s, 0) * R2: rank 2 up to double rounding (det ~ 1e-17)
    Rank1Exact,    // A = R1 * diag(1, 0, 0): cof(A) == 0 exactly
    Rank1Rounded   // A = R1 * diag(1, 0, 0) * R2: rank 1 up to double rounding
};
struct NormalCase {
    std::string name;
    CaseKind kind = CaseKind::General;
    double kappa = 1.0;      // largest / smallest nonzero axis scale
    double magnitude = 1.0;  // overall uniform scale m
    int negative_axes = 0;   // 0, 1 (x mirrored) or 3 (all three)
    double rim_cutoff = 0.1; // rank-2 cases: object normals with |q_hat . n| below this are resampled
};
// The cases run_stability_suite() uses, in table order.
std::vector<NormalCase> default_normal_cases();

// Rows (one per method) for one case. Normals: for General cases, even samples are uniform on
// the object-space sphere, odd samples are the object normals of uniform world-space
// directions (n = A^T w), which exercises the weak direction of A^-T (the eps*kappa worst case).
// Singular cases use object-uniform normals; rank-2 cases skip rim normals (|q.n| < rim_cutoff
// for q the unit null vector of A), where the flattened surface folds over and float rounding
// of cof(A) = p q^T is amplified by 1/|q.n|, and are compared as lines (angle folded into
// [0, pi/2], flips -1: a flattened plane has no side).
std::vector<StabilityRow> normal_case_rows(const NormalCase& c, uint64_t seed, int samples);

// Deep stack: 5,000 push+rotate(theta_k, axis_k) (|theta| <= 0.01) followed by the 5,000 inverse
// rotations in reverse order (10,000 rotations that compose to I), on lambert::ModelStack and,
// for contrast, a float glm::mat4; then 5,000 pops back to depth 0. Plus 10,000 push + random
// transform followed by 10,000 pops, each pop checked bitwise against the saved matrix.
std::vector<StabilityRow> stack_rows(uint64_t seed);

// Objects at distance 1e6, 1e7, 1e8 with the eye 10 units away: float translation from
// lambert::camera_relative() (subtract in double, then convert) vs float(model) - float(eye).
std::vector<StabilityRow> translation_rows(uint64_t seed, int samples);

// Grazing light (N.L = 0, +-1e-7, axis-aligned exact and random orientations) through
// diffuse_factor(), and safe_normalize() on unit, unnormalized, tiny, zero, huge, NaN, Inf input.
std::vector<StabilityRow> lighting_rows(uint64_t seed, int samples);

// Everything above, in table order. `samples` is per normal case / translation / lighting row.
std::vector<StabilityRow> run_stability_suite(uint64_t seed, int samples);

// Markdown: one table per group, with that group's column headings, in order of appearance.
std::string to_markdown(const std::vector<StabilityRow>& rows);

}  // namespace lambert::analysis
