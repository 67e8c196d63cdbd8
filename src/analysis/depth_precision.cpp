#include "analysis/depth_precision.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

namespace lambert::analysis {

const char* to_string(DepthMapping m) {
    return m == DepthMapping::Reverse ? "reverse-Z (1 at near, GREATER)" : "conventional (0 at near, LESS)";
}

Camera depth_camera(double z_near, double z_far) {
    Camera c;
    c.eye = glm::dvec3(0.0);
    c.target = glm::dvec3(0.0, 0.0, -1.0);
    c.up = glm::dvec3(0.0, 1.0, 0.0);
    c.fov_y_degrees = 45.0;
    c.z_near = z_near;
    c.z_far = z_far;
    return c;
}

glm::dmat4 depth_square(const Camera& cam, double aspect, double distance) {
    const glm::dvec3 forward = glm::normalize(cam.target - cam.eye);
    const double half = 1.5 * distance * std::tan(0.5 * glm::radians(cam.fov_y_degrees)) * std::max(aspect, 1.0);
    return glm::scale(glm::translate(glm::dmat4(1.0), cam.eye + distance * forward), glm::dvec3(half, half, 1.0));
}

float emulated_depth(DepthMapping m, const Camera& cam, double aspect, const glm::dmat4& model, glm::vec3 vertex) {
    // As Renderer::record and lit.vert: both matrices reach the GPU as float.
    const glm::mat4 view_proj(projection(cam, aspect, m) * view_rotation(cam));
    const glm::mat4 model_f(camera_relative(cam, model));
    const glm::vec4 p = model_f * glm::vec4(vertex, 1.0f);
    const glm::vec4 clip = view_proj * p;
    return clip.z / clip.w;
}

namespace {

constexpr glm::vec3 kCorners[] = {{-1.0f, -1.0f, 0.0f}, {1.0f, -1.0f, 0.0f}, {1.0f, 1.0f, 0.0f}, {-1.0f, 1.0f, 0.0f}};

// The depth test of mapping m: does a fragment of depth `a` replace the stored depth `b`?
bool passes(DepthMapping m, float a, float b) { return m == DepthMapping::Reverse ? a > b : a < b; }
float cleared(DepthMapping m) { return m == DepthMapping::Reverse ? 0.0f : 1.0f; }

// d(z) and d'(z) in double for eye distance z.
void depth_function(DepthMapping m, double n, double f, double z, double& d, double& slope) {
    const bool inf = std::isinf(f);
    if (m == DepthMapping::Reverse) {
        d = inf ? n / z : n * (f - z) / (z * (f - n));
        slope = inf ? -n / (z * z) : -n * f / ((f - n) * z * z);
    } else {
        d = inf ? 1.0 - n / z : f * (z - n) / (z * (f - n));
        slope = inf ? n / (z * z) : n * f / ((f - n) * z * z);
    }
}

std::string gap_text(double g) {
    if (std::isnan(g)) return "none";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0e", g);
    return buf;
}

std::string bound_text(double b) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1e", b);
    return buf;
}

}  // namespace

bool resolves(DepthMapping m, const Camera& cam, double aspect, double distance, double gap) {
    const glm::dmat4 nearer = depth_square(cam, aspect, distance);
    const glm::dmat4 farther = depth_square(cam, aspect, distance * (1.0 + gap));
    for (const glm::vec3& a : kCorners) {
        const float dn = emulated_depth(m, cam, aspect, nearer, a);
        if (!(dn >= 0.0f && dn <= 1.0f) || !passes(m, dn, cleared(m))) return false;  // clipped, or lost to the clear
        for (const glm::vec3& b : kCorners)
            if (!passes(m, dn, emulated_depth(m, cam, aspect, farther, b))) return false;
    }
    return true;
}

double theoretical_gap(DepthMapping m, double z_near, double z_far, double distance) {
    double d = 0.0, slope = 0.0;
    depth_function(m, z_near, z_far, distance, d, slope);
    const float df = float(d);
    const double ulp = double(std::nextafter(df, 2.0f)) - double(df);
    // The positions are floats too: two distances closer than their own spacing are one.
    const float zf = float(distance);
    const double position = (double(std::nextafter(zf, 2.0f * zf)) - double(zf)) / distance;
    return std::max(ulp / (distance * std::abs(slope)), position);
}

std::vector<DepthRow> run_depth_table(double aspect) {
    std::vector<DepthRow> rows;
    const double inf = std::numeric_limits<double>::infinity();
    for (DepthMapping m : {DepthMapping::Conventional, DepthMapping::Reverse})
        for (double n : kDepthNears)
            for (double f : {kDepthFiniteFar, inf})
                for (double z : kDepthDistances) {
                    if (z < n) continue;
                    const Camera cam = depth_camera(n, f);
                    DepthRow r{m, n, f, z, std::numeric_limits<double>::quiet_NaN(), theoretical_gap(m, n, f, z)};
                    for (double g : kDepthGaps) {  // largest first: stop at the first one lost
                        if (!resolves(m, cam, aspect, z, g)) break;
                        r.smallest = g;
                    }
                    rows.push_back(r);
                }
    return rows;
}

std::string depth_table_markdown(const std::vector<DepthRow>& rows) {
    std::ostringstream out;
    const double inf = std::numeric_limits<double>::infinity();
    auto find = [&](DepthMapping m, double n, double f, double z) -> const DepthRow* {
        for (const DepthRow& r : rows)
            if (r.mapping == m && r.z_near == n && r.z_far == f && r.distance == z) return &r;
        return nullptr;
    };
    for (double n : kDepthNears) {
        out << "\nnear = " << bound_text(n) << ": smallest relative gap resolved (theoretical bound)\n\n"
            << "| distance | conventional, far 1e8 | conventional, far inf | reverse-Z, far 1e8 | reverse-Z, far inf |\n"
            << "|---:|---:|---:|---:|---:|\n";
        for (double z : kDepthDistances) {
            if (z < n) continue;
            out << "| " << gap_text(z);
            for (DepthMapping m : {DepthMapping::Conventional, DepthMapping::Reverse})
                for (double f : {kDepthFiniteFar, inf}) {
                    const DepthRow* r = find(m, n, f, z);
                    out << " | " << (r ? gap_text(r->smallest) + " (" + bound_text(r->bound) + ")" : "?");
                }
            out << " |\n";
        }
    }
    return out.str();
}

}  // namespace lambert::analysis
