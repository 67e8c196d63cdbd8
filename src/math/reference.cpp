#include "math/reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

namespace lambert {

namespace {

// x^e with GL's convention pow(0, 0) = 1 (std::pow agrees; stated here because it is the contract).
double gl_pow(double x, double e) { return e == 0.0 ? 1.0 : std::pow(x, e); }

// Length of v and the unit vector along it, scaled by the largest component first so that
// neither 1e200 nor 1e-200 loses its direction to overflow or underflow; the unit vector is zero
// when v has no usable direction (zero, NaN or infinite components).
struct Direction {
    glm::dvec3 unit{0.0};
    double length = 0.0;
};
Direction direction_of(const glm::dvec3& v) {
    const double big = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (!(big > 0.0) || !std::isfinite(big)) return {glm::dvec3(0.0), big};
    const glm::dvec3 s = v / big;
    const double len = glm::length(s);
    return {s / len, big * len};
}

glm::dvec3 unit_or_zero(const glm::dvec3& v) { return direction_of(v).unit; }

double cos_degrees(double deg) { return std::cos(deg * std::numbers::pi / 180.0); }

struct Incidence {
    glm::dvec3 to_light{0.0};  // unit L, or zero when the light sits on the point
    double factor = 1.0;       // att * spot
};

Incidence incidence(const Light& l, const glm::dvec3& p) {
    Incidence in;
    if (l.type == LightType::Directional) {
        in.to_light = unit_or_zero(l.direction);
        return in;
    }
    const Direction lv = direction_of(l.position - p);
    const double d = lv.length;
    in.to_light = lv.unit;
    const double k = l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d * d;
    // k > 0 unless k0 = 0 and d = 0; the factor is kept finite there so that 0 * factor is 0.
    in.factor = std::min(1.0 / k, std::numeric_limits<double>::max());
    if (std::isfinite(l.range)) {
        const double r = d / l.range;
        in.factor *= std::clamp(1.0 - r * r * r * r, 0.0, 1.0);
    }
    if (l.type == LightType::Spot) {
        const double t = glm::dot(-in.to_light, unit_or_zero(l.spot_direction));
        double spot = 1.0;  // GL: cutoff 180 means no cone, whatever the exponent
        if (l.spot_cutoff != 180.0) spot = t >= cos_degrees(l.spot_cutoff) ? gl_pow(std::max(t, 0.0), l.spot_exponent) : 0.0;
        if (l.spot_inner_cutoff < l.spot_cutoff) {
            const double co = cos_degrees(l.spot_cutoff), ci = cos_degrees(l.spot_inner_cutoff);
            const double s = std::clamp((t - co) / (ci - co), 0.0, 1.0);
            spot *= s * s;
        }
        in.factor *= spot;
    }
    return in;
}

}  // namespace

glm::dvec3 shade(const Material& m, const Lighting& lighting, const SurfacePoint& pt) {
    glm::dvec3 c = m.emission + m.ambient * lighting.ambient;
    const glm::dvec3& n = pt.normal;
    const glm::dvec3& v = pt.to_viewer;
    for (const Light& l : lighting.lights) {
        const Incidence in = incidence(l, pt.position);
        if (in.factor == 0.0) continue;  // outside the cone or the range: no term at all (also no 0 * inf)
        const glm::dvec3& L = in.to_light;
        const double n_dot_l = glm::dot(n, L);
        glm::dvec3 term = m.ambient * l.ambient + std::max(n_dot_l, 0.0) * m.diffuse * l.diffuse;
        if (n_dot_l > 0.0) {  // f_i
            double s = 0.0;
            if (lighting.specular_model == SpecularModel::BlinnPhong) {
                const glm::dvec3 h = L + v;
                // |L + v| <= 1e-6: L and v opposite to within 1e-6 rad, where the half vector's
                // direction is not defined (in float, only rounding noise): S = 0.
                const double len = glm::length(h);
                if (len > 1e-6) s = gl_pow(std::max(glm::dot(n, h / len), 0.0), m.shininess);
            } else {
                const glm::dvec3 r = 2.0 * n_dot_l * n - L;
                s = gl_pow(std::max(glm::dot(r, v), 0.0), m.shininess);
            }
            term += s * m.specular * l.specular;
        }
        c += in.factor * term;
    }
    return c;
}

glm::dvec3 shade(const glm::dvec3& color, const glm::dvec3& ambient, std::span<const Light> lights,
                 const glm::dvec3& unit_normal) {
    glm::dvec3 sum = color * ambient;
    for (const Light& l : lights) {
        const double n_dot_l = glm::dot(glm::normalize(l.direction), unit_normal);
        sum += color * l.diffuse * std::max(n_dot_l, 0.0);
    }
    return sum;
}

uint8_t to_unorm8(double v) {
    if (!(v > 0.0)) return 0;  // also NaN -> 0
    if (v >= 1.0) return 255;
    return static_cast<uint8_t>(std::lround(v * 255.0));
}

}  // namespace lambert
