#include "analysis/normal_methods.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <tuple>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/matrix_operation.hpp>
#include <glm/matrix.hpp>

#include "math/camera.hpp"
#include "math/model_stack.hpp"
#include "math/normal_matrix.hpp"

namespace lambert::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr long double kPi = 3.141592653589793238462643383279502884L;

// splitmix64: tiny, deterministic on every platform, good enough for sampling.
class Rng {
public:
    explicit Rng(uint64_t seed) : s_(seed) {}
    uint64_t next() {
        uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    glm::dvec3 unit_vector() {  // uniform on the sphere
        const double z = uniform(-1.0, 1.0), phi = uniform(0.0, 2.0 * std::numbers::pi);
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        return {r * std::cos(phi), r * std::sin(phi), z};
    }
    glm::dmat3 rotation() {  // uniform (Haar) rotation from a uniform unit quaternion (Shoemake)
        const double u1 = uniform(), u2 = uniform(0.0, 2.0 * std::numbers::pi), u3 = uniform(0.0, 2.0 * std::numbers::pi);
        const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
        return glm::mat3_cast(glm::dquat(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3)));
    }

private:
    uint64_t s_;
};

uint64_t stream_seed(uint64_t seed, uint64_t stream) { return Rng(seed ^ (stream * 0xD1B54A32D192ED03ull)).next(); }
uint64_t name_hash(const std::string& s) {  // FNV-1a: a per-case stream that survives reordering
    uint64_t h = 0xcbf29ce484222325ull;
    for (char ch : s) h = (h ^ static_cast<unsigned char>(ch)) * 0x100000001b3ull;
    return h;
}

// ---- long double vectors (the reference) ----
using LVec = glm::vec<3, long double>;
LVec to_l(const glm::vec3& v) { return LVec(v.x, v.y, v.z); }
LVec to_l(const glm::dvec3& v) { return LVec(v.x, v.y, v.z); }
long double ldot(const LVec& a, const LVec& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
LVec lcross(const LVec& a, const LVec& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
long double llength(const LVec& a) { return std::sqrt(ldot(a, a)); }
long double angle_between(const LVec& a, const LVec& b) { return std::atan2(llength(lcross(a, b)), ldot(a, b)); }

struct LCofactor {
    LVec col[3];  // cof(A) = det(A) A^-T: columns a1 x a2, a2 x a0, a0 x a1
    long double det = 0.0L;
};
LCofactor cofactor_l(const glm::dmat3& a) {
    const LVec a0 = to_l(a[0]), a1 = to_l(a[1]), a2 = to_l(a[2]);
    LCofactor c{{lcross(a1, a2), lcross(a2, a0), lcross(a0, a1)}, 0.0L};
    c.det = ldot(a0, c.col[0]);
    return c;
}
LVec apply(const LCofactor& c, const LVec& n) { return c.col[0] * n.x + c.col[1] * n.y + c.col[2] * n.z; }

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool is_zero(const glm::vec3& v) { return v.x == 0.0f && v.y == 0.0f && v.z == 0.0f; }

glm::dmat3 diag(double x, double y, double z) { return glm::diagonal3x3(glm::dvec3(x, y, z)); }

// Error statistics of one row: max and nearest-rank 99th percentile.
void finish(StabilityRow& row, std::vector<double>& err) {
    if (err.empty()) {
        row.max_err = row.p99_err = kNaN;
        return;
    }
    std::sort(err.begin(), err.end());
    row.max_err = err.back();
    const auto rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(err.size())));
    row.p99_err = err[std::max<std::size_t>(rank, 1) - 1];
}

std::string cell(const std::string& text) {  // a markdown table cell: '|' escaped
    std::string r;
    for (char ch : text) r += ch == '|' ? std::string("\\|") : std::string(1, ch);
    return r;
}

std::string fmt(double x) {
    if (std::isnan(x)) return "n/a";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", x);
    return buf;
}

}  // namespace

const char* to_string(NormalMethod m) {
    switch (m) {
        case NormalMethod::Mat3Model: return "(a) mat3(model) float";
        case NormalMethod::FloatInverseTranspose: return "(b) inverseTranspose float";
        case NormalMethod::ShaderInverse: return "(c) shader transpose(inverse) float";
        case NormalMethod::Lambert: return "(d) lambert normal_matrix";
    }
    return "?";
}

glm::vec3 transform_normal(NormalMethod m, const glm::dmat3& a, const glm::vec3& n) {
    const glm::mat3 af(a);  // the float model matrix the GPU would receive
    switch (m) {
        case NormalMethod::Mat3Model: return af * n;
        case NormalMethod::FloatInverseTranspose: return glm::inverseTranspose(af) * n;
        case NormalMethod::ShaderInverse: return glm::transpose(glm::inverse(af)) * n;
        case NormalMethod::Lambert: return glm::mat3(normal_matrix(a).matrix) * n;
    }
    return glm::vec3(0.0f);
}

glm::vec3 shader_normalize(NormalMethod m, const glm::vec3& v) {
    return m == NormalMethod::Lambert ? safe_normalize(v) : glsl_normalize(v);
}

glm::vec3 glsl_normalize(const glm::vec3& v) { return v * (1.0f / std::sqrt(glm::dot(v, v))); }

glm::vec3 safe_normalize(const glm::vec3& v) {
    const float len2 = glm::dot(v, v);
    if (!(len2 > 1e-30f) || std::isinf(len2)) return glm::vec3(0.0f);
    return v * (1.0f / std::sqrt(len2));
}

float glsl_max(float x, float y) { return x < y ? y : x; }

float diffuse_factor(const glm::vec3& l, const glm::vec3& n) { return glsl_max(glm::dot(l, n), 0.0f); }

double StabilityRow::ratio() const { return floor > 0.0 ? max_err / floor : kNaN; }

// ---------------------------------------------------------------- normals

std::vector<NormalCase> default_normal_cases() {
    std::vector<NormalCase> cases;
    const char* kappa_names[] = {"1", "10", "1e2", "1e4", "1e5", "1e6", "1e7", "1e8"};
    const double kappas[] = {1.0, 10.0, 1e2, 1e4, 1e5, 1e6, 1e7, 1e8};
    for (int i = 0; i < 8; ++i)
        cases.push_back({std::string("kappa=") + kappa_names[i], CaseKind::General, kappas[i], 1.0, 0});
    const char* mag_names[] = {"1e-30", "1e-20", "1e-10", "1", "1e10", "1e20", "1e30"};
    const double mags[] = {1e-30, 1e-20, 1e-10, 1.0, 1e10, 1e20, 1e30};
    for (double kappa : {1.0, 1e4})
        for (int i = 0; i < 7; ++i)
            cases.push_back({std::string("mag=") + mag_names[i] + (kappa > 1.0 ? " kappa=1e4" : ""),
                             CaseKind::General, kappa, mags[i], 0});
    cases.push_back({"mirror x (1 axis) kappa=1e2", CaseKind::General, 1e2, 1.0, 1});
    cases.push_back({"mirror xyz (3 axes) kappa=1e2", CaseKind::General, 1e2, 1.0, 3});
    cases.push_back({"rank 2 exact (R1*diag(1,s,0)) kappa=10", CaseKind::Rank2Exact, 10.0, 1.0, 0, 0.0});
    cases.push_back({"rank 2 rounded (R1*diag(1,s,0)*R2) kappa=10, rim excluded", CaseKind::Rank2Rounded, 10.0,
                     1.0, 0, 0.1});
    cases.push_back({"rank 2 rounded (R1*diag(1,s,0)*R2) kappa=10, rim included", CaseKind::Rank2Rounded, 10.0,
                     1.0, 0, 0.0});
    cases.push_back({"rank 1 exact (R1*diag(1,0,0))", CaseKind::Rank1Exact, 1.0, 1.0, 0});
    cases.push_back({"rank 1 rounded (R1*diag(1,0,0)*R2)", CaseKind::Rank1Rounded, 1.0, 1.0, 0});
    return cases;
}

std::vector<StabilityRow> normal_case_rows(const NormalCase& c, uint64_t seed, int samples) {
    Rng rng(stream_seed(seed, name_hash(c.name)));
    constexpr int kMethods = 4;
    std::vector<StabilityRow> rows(kMethods);
    std::vector<double> err[kMethods];
    const bool rank2 = c.kind == CaseKind::Rank2Exact || c.kind == CaseKind::Rank2Rounded;
    const bool rank1 = c.kind == CaseKind::Rank1Exact || c.kind == CaseKind::Rank1Rounded;
    for (int m = 0; m < kMethods; ++m) {
        rows[m] = StabilityRow{"normals", c.name, to_string(kAllMethods[m]), samples, 0, 0, 0, 0, rank2 ? -1 : 0,
                               kFloatEps * c.kappa};
        err[m].reserve(static_cast<std::size_t>(samples));
    }
    const double sg0 = c.negative_axes >= 1 ? -1.0 : 1.0, sg12 = c.negative_axes >= 3 ? -1.0 : 1.0;
    for (int i = 0; i < samples; ++i) {
        const glm::dmat3 r1 = rng.rotation(), r2 = rng.rotation();
        const double s = std::pow(c.kappa, rng.uniform());  // log-uniform in [1, kappa]
        glm::dmat3 a;
        switch (c.kind) {
            case CaseKind::General:
                a = r1 * diag(c.magnitude * sg0, c.magnitude * sg12 * s, c.magnitude * sg12 * c.kappa) * r2;
                break;
            case CaseKind::Rank2Exact: a = r1 * diag(1.0, s, 0.0); break;
            case CaseKind::Rank2Rounded: a = r1 * diag(1.0, s, 0.0) * r2; break;
            case CaseKind::Rank1Exact: a = r1 * diag(1.0, 0.0, 0.0); break;
            case CaseKind::Rank1Rounded: a = r1 * diag(1.0, 0.0, 0.0) * r2; break;
        }
        const LCofactor cof = cofactor_l(a);
        glm::vec3 n;
        if (c.kind == CaseKind::General && (i & 1)) {
            // The object normal of a uniform world direction w: n = A^T w, so that A^-T n ~ w.
            const LVec w = to_l(rng.unit_vector());
            const LVec t(ldot(to_l(a[0]), w), ldot(to_l(a[1]), w), ldot(to_l(a[2]), w));
            n = glm::vec3(t / llength(t));
        } else if (rank2) {
            // cof(A) = p q^T for rank 2: q_j = col_j . p_hat. Reject rim normals (|q_hat . n| < cutoff).
            const LVec* p = &cof.col[0];  // the longest column: p times its q_j
            for (const LVec& col : cof.col) p = llength(col) > llength(*p) ? &col : p;
            const LVec ph = *p / llength(*p);
            LVec q(ldot(cof.col[0], ph), ldot(cof.col[1], ph), ldot(cof.col[2], ph));
            q = q / llength(q);
            do n = glm::vec3(rng.unit_vector());
            while (std::abs(ldot(q, to_l(n))) < static_cast<long double>(c.rim_cutoff));
        } else {
            n = glm::vec3(rng.unit_vector());
        }
        // Reference direction: A^-T n = cof(A) n / det(A).
        LVec ref = apply(cof, to_l(n));
        if (cof.det < 0.0L) ref = -ref;
        for (int m = 0; m < kMethods; ++m) {
            const glm::vec3 out = shader_normalize(kAllMethods[m], transform_normal(kAllMethods[m], a, n));
            StabilityRow& row = rows[m];
            if (!finite(out)) {
                ++row.nonfinite;
                continue;
            }
            if (is_zero(out)) {
                ++row.zero;
                continue;
            }
            if (rank1) continue;  // no reference: a line has no normal
            long double ang = angle_between(to_l(out), ref);
            if (rank2) ang = std::min(ang, kPi - ang);  // a flattened plane has no side
            else if (ang > kPi / 2) ++row.flips;
            err[m].push_back(static_cast<double>(ang));
        }
    }
    for (int m = 0; m < kMethods; ++m) finish(rows[m], err[m]);
    return rows;
}

// ---------------------------------------------------------------- stack

namespace {
double max_abs_diff(const glm::dmat4& a, const glm::dmat4& b) {
    double r = 0.0;
    for (int c = 0; c < 4; ++c)
        for (int i = 0; i < 4; ++i) r = std::max(r, std::abs(a[c][i] - b[c][i]));
    return r;
}
bool bitwise_equal(const glm::dmat4& a, const glm::dmat4& b) {
    for (int c = 0; c < 4; ++c)
        for (int i = 0; i < 4; ++i)
            if (std::bit_cast<uint64_t>(a[c][i]) != std::bit_cast<uint64_t>(b[c][i])) return false;
    return true;
}
}  // namespace

std::vector<StabilityRow> stack_rows(uint64_t seed) {
    Rng rng(stream_seed(seed, 2));
    constexpr int kHalf = 5000;
    const glm::dmat4 identity(1.0);
    std::vector<std::pair<double, glm::dvec3>> seq(kHalf);
    for (auto& [theta, axis] : seq) {
        theta = rng.uniform(-0.01, 0.01);
        axis = rng.unit_vector();
    }
    ModelStack st;
    glm::mat4 f(1.0f);
    for (const auto& [theta, axis] : seq) {
        st.push();
        st.rotate(theta, axis);
        f = glm::rotate(f, static_cast<float>(theta), glm::vec3(axis));
    }
    for (auto it = seq.rbegin(); it != seq.rend(); ++it) {
        st.rotate(-it->first, it->second);
        f = glm::rotate(f, -static_cast<float>(it->first), glm::vec3(it->second));
    }
    StabilityRow dbl{"stack", "10,000 nested rotations composing to I (depth 5,000)", "lambert::ModelStack (double)",
                     2 * kHalf, max_abs_diff(st.top(), identity), kNaN, 0, 0, 0, 0.0};
    StabilityRow flt{"stack", dbl.name, "float glm::mat4 (contrast)", 2 * kHalf,
                     max_abs_diff(glm::dmat4(f), identity), kNaN, 0, 0, 0, 0.0};
    for (int k = 0; k < 16; ++k) {
        dbl.nonfinite += std::isfinite(st.top()[k / 4][k % 4]) ? 0 : 1;
        flt.nonfinite += std::isfinite(f[k / 4][k % 4]) ? 0 : 1;
    }
    for (int k = 0; k < kHalf; ++k) st.pop();
    dbl.flips = bitwise_equal(st.top(), identity) && st.depth() == 0 ? 0 : 1;

    // 10,000 push + random transform, then 10,000 pops, each checked against the saved top.
    constexpr int kDepth = 10000;
    ModelStack ps;
    std::vector<glm::dmat4> saved;
    saved.reserve(kDepth);
    for (int k = 0; k < kDepth; ++k) {
        saved.push_back(ps.top());
        ps.push();
        switch (rng.next() % 3) {
            case 0: ps.rotate(rng.uniform(-3.0, 3.0), rng.unit_vector()); break;
            case 1: ps.scale(glm::dvec3(rng.uniform(0.9, 1.1), rng.uniform(0.9, 1.1), rng.uniform(0.9, 1.1))); break;
            default: ps.translate(rng.unit_vector() * rng.uniform(0.0, 10.0)); break;
        }
    }
    StabilityRow pp{"stack", "10,000 push + transform, then 10,000 pop", "lambert::ModelStack (double)", kDepth,
                    0.0, kNaN, 0, 0, 0, 0.0};
    for (int k = kDepth - 1; k >= 0; --k) {
        ps.pop();
        if (!bitwise_equal(ps.top(), saved[static_cast<std::size_t>(k)])) {
            ++pp.flips;
            pp.max_err = std::max(pp.max_err, max_abs_diff(ps.top(), saved[static_cast<std::size_t>(k)]));
        }
    }
    if (ps.depth() != 0) ++pp.flips;
    return {dbl, flt, pp};
}

// ---------------------------------------------------------------- translation

std::vector<StabilityRow> translation_rows(uint64_t seed, int samples) {
    Rng rng(stream_seed(seed, 3));
    constexpr double kDistance = 10.0;
    std::vector<StabilityRow> rows;
    const char* names[] = {"object at 1e6, eye 10 away", "object at 1e7, eye 10 away", "object at 1e8, eye 10 away"};
    const double dists[] = {1e6, 1e7, 1e8};
    for (int d = 0; d < 3; ++d) {
        StabilityRow rel{"translation", names[d], "lambert::camera_relative then float", samples, 0, 0, 0, 0, 0,
                         kFloatEps};
        StabilityRow naive{"translation", names[d], "float(model) - float(eye) (naive)", samples, 0, 0, 0, 0, 0,
                           kFloatEps};
        std::vector<double> e_rel, e_naive;
        for (int i = 0; i < samples; ++i) {
            const glm::dvec3 t = rng.unit_vector() * dists[d];
            Camera cam;
            cam.eye = t + rng.unit_vector() * kDistance;
            cam.target = t;
            const glm::dmat4 model = glm::translate(glm::dmat4(1.0), t) * glm::dmat4(rng.rotation());
            const LVec exact = to_l(t) - to_l(cam.eye);
            const glm::vec3 got_rel = glm::vec3(glm::mat4(camera_relative(cam, model))[3]);
            const glm::vec3 got_naive = glm::vec3(glm::mat4(model)[3]) - glm::vec3(cam.eye);
            for (auto [got, row, errs] : {std::tuple{got_rel, &rel, &e_rel}, std::tuple{got_naive, &naive, &e_naive}}) {
                if (!finite(got)) {
                    ++row->nonfinite;
                    continue;
                }
                errs->push_back(static_cast<double>(llength(to_l(got) - exact) / kDistance));
            }
        }
        finish(rel, e_rel);
        finish(naive, e_naive);
        rows.push_back(rel);
        rows.push_back(naive);
    }
    return rows;
}

// ---------------------------------------------------------------- lighting

std::vector<StabilityRow> lighting_rows(uint64_t seed, int samples) {
    Rng rng(stream_seed(seed, 4));
    std::vector<StabilityRow> rows;
    const char* t_names[] = {"0", "-1e-7", "+1e-7"};
    const float ts[] = {0.0f, -1e-7f, 1e-7f};
    auto record = [](StabilityRow& row, std::vector<double>& errs, float got, long double exact) {
        if (!std::isfinite(got)) {
            ++row.nonfinite;
            return;
        }
        if (got == 0.0f) ++row.zero;
        if (got < 0.0f) ++row.flips;
        errs.push_back(static_cast<double>(std::abs(static_cast<long double>(got) - std::max(exact, 0.0L))));
    };
    // Axis-aligned: L = +-e_k, N = t L + (+-e_j) in float, so dot(L, N) == t exactly.
    for (int ti = 0; ti < 3; ++ti) {
        StabilityRow row{"lighting", std::string("N.L = ") + t_names[ti] + " exact (axis-aligned)",
                         "diffuse max(dot(L,N),0) twin", 0, 0, 0, 0, 0, 0, 0.0};
        std::vector<double> errs;
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j) {
                if (j == k) continue;
                for (float sl : {1.0f, -1.0f})
                    for (float sn : {1.0f, -1.0f}) {
                        glm::vec3 l(0.0f), n(0.0f);
                        l[k] = sl;
                        n[k] = sl * ts[ti];
                        n[j] = sn * std::sqrt(1.0f - ts[ti] * ts[ti]);
                        record(row, errs, diffuse_factor(l, n), ldot(to_l(l), to_l(n)));
                        ++row.samples;
                    }
            }
        finish(row, errs);
        rows.push_back(row);
    }
    // Random orientation: the float rounding of L and N moves the exact dot by ~1e-8, so the
    // sign of the computed dot is only certain beyond the float dot bound gamma_3 ~ 3 eps.
    for (int ti = 0; ti < 3; ++ti) {
        StabilityRow row{"lighting", std::string("N.L = ") + t_names[ti] + " random orientation",
                         "diffuse max(dot(L,N),0) twin", samples, 0, 0, 0, 0, 0, 3.0 * kFloatEps};
        std::vector<double> errs;
        for (int i = 0; i < samples; ++i) {
            const glm::dvec3 l = rng.unit_vector();
            glm::dvec3 p = rng.unit_vector();
            p = glm::normalize(p - glm::dot(p, l) * l);
            const double t = ts[ti];
            const glm::vec3 lf(l), nf(t * l + std::sqrt(1.0 - t * t) * p);
            record(row, errs, diffuse_factor(lf, nf), ldot(to_l(lf), to_l(nf)));
        }
        finish(row, errs);
        rows.push_back(row);
    }
    // safe_normalize on every kind of input. max/p99 err: max(| |out| - 1 |, angle(out, in)).
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    const char* kinds[] = {"unit", "unnormalized, len(v) in 1e-10..1e10", "tiny, len(v) in 1e-44..1e-15.1",
                           "zero (+-0)", "huge, len(v) in 1e19.5..1e38 (dot(v,v) overflows)", "NaN component",
                           "Inf component"};
    for (int kind = 0; kind < 7; ++kind) {
        StabilityRow row{"lighting", std::string("safe_normalize: ") + kinds[kind], "safe_normalize twin", samples,
                         0, 0, 0, 0, 0, kFloatEps};
        std::vector<double> errs;
        for (int i = 0; i < samples; ++i) {
            const glm::dvec3 dir = rng.unit_vector();
            glm::vec3 v(dir);
            switch (kind) {
                case 1: v = glm::vec3(dir * std::pow(10.0, rng.uniform(-10.0, 10.0))); break;
                case 2: v = glm::vec3(dir * std::pow(10.0, rng.uniform(-44.0, -15.1))); break;
                case 3: v = glm::vec3(std::copysign(0.0f, v.x), std::copysign(0.0f, v.y), std::copysign(0.0f, v.z)); break;
                case 4: v = glm::vec3(dir * std::pow(10.0, rng.uniform(19.5, 38.0))); break;
                case 5: v[static_cast<int>(rng.next() % 3)] = nan; break;
                case 6: v[static_cast<int>(rng.next() % 3)] = (rng.next() & 1) ? inf : -inf; break;
                default: break;
            }
            const glm::vec3 out = safe_normalize(v);
            if (!finite(out)) {
                ++row.nonfinite;
                continue;
            }
            if (is_zero(out)) {
                ++row.zero;
                continue;
            }
            const long double ang = angle_between(to_l(out), to_l(v));
            if (ang > kPi / 2) ++row.flips;
            errs.push_back(static_cast<double>(std::max(std::abs(llength(to_l(out)) - 1.0L), ang)));
        }
        finish(row, errs);
        rows.push_back(row);
    }
    return rows;
}

// ---------------------------------------------------------------- suite and table

std::vector<StabilityRow> run_stability_suite(uint64_t seed, int samples) {
    std::vector<StabilityRow> rows;
    for (const NormalCase& c : default_normal_cases()) {
        auto r = normal_case_rows(c, seed, samples);
        rows.insert(rows.end(), r.begin(), r.end());
    }
    for (auto part : {stack_rows(seed), translation_rows(seed, samples), lighting_rows(seed, samples)})
        rows.insert(rows.end(), part.begin(), part.end());
    return rows;
}

std::string to_markdown(const std::vector<StabilityRow>& rows) {
    struct Heading {
        const char* group;
        const char* title;
        const char* columns;
        const char* notes;
    };
    static const Heading headings[] = {
        {"normals", "Normal transform: angular error vs long double A^-T (rad)",
         "| case | method | n | max err | p99 err | non-finite | zero | flips >pi/2 | floor eps*kappa | max/floor |",
         "A = m R1 diag(1, s, kappa) R2, fresh uniform rotations per sample, s log-uniform in [1, kappa]; even "
         "samples: uniform object normals, odd: object normals of uniform world directions. eps = 2^-24. "
         "(a)-(c) renormalize with GLSL normalize, (d) with safe_normalize. Errors exclude non-finite/zero "
         "results. Rank 2: compared as lines; rank 1: no reference, zero = no normal (correct)."},
        {"stack", "Model stack", "| case | method | steps | max abs entry diff | - | non-finite | - | not bitwise restored | - | - |",
         "Drift: max abs entry of (top - I) after the rotations; restore: pops compared bitwise with the saved matrices."},
        {"translation", "Huge translations: float translation error / 10-unit distance",
         "| case | method | n | max err | p99 err | non-finite | - | - | floor eps | max/floor |",
         "Error: length of (float translation - exact t - eye) / 10, exact in long double."},
        {"lighting", "Grazing light and safe_normalize (float twins of lighting.glsl)",
         "| case | method | n | max err | p99 err | non-finite | exactly zero | negative / reversed | floor | max/floor |",
         "Diffuse: abs(max(dot,0) - max(exact dot of the float vectors, 0)), floor gamma_3 = 3 eps. safe_normalize: "
         "max(abs(len(out) - 1), angle(out, in)) over non-zero outputs."},
    };
    std::ostringstream out;
    for (const Heading& h : headings) {
        bool any = false;
        for (const StabilityRow& r : rows) {
            if (r.group != h.group) continue;
            if (!any) {
                out << "\n### " << h.title << "\n\n" << h.columns << "\n|---|---|--:|--:|--:|--:|--:|--:|--:|--:|\n";
                any = true;
            }
            out << "| " << cell(r.name) << " | " << cell(r.method) << " | " << r.samples << " | " << fmt(r.max_err) << " | "
                << fmt(r.p99_err) << " | " << r.nonfinite << " | " << r.zero << " | "
                << (r.flips < 0 ? std::string("n/a") : std::to_string(r.flips)) << " | "
                << (r.floor > 0.0 ? fmt(r.floor) : std::string("-")) << " | " << fmt(r.ratio()) << " |\n";
        }
        if (any) out << "\n" << h.notes << "\n";
    }
    return out.str();
}

}  // namespace lambert::analysis
