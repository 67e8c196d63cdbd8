#include "bench/accuracy_footprint.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "math/reference.hpp"
#include "math/reference_camera.hpp"

namespace lambert::bench {
namespace {

// Texel coordinates (s, t) where `ray` meets the plane y = 0.
glm::dvec2 floor_hit(const TexturedPlane& plane, const Ray& ray) {
    if (!(ray.direction.y < 0.0) || !(ray.origin.y > 0.0))
        throw std::invalid_argument("textured floor: a ray misses the floor (it must fill the frame, seen from above)");
    const double d = -ray.origin.y / ray.direction.y;
    const double k = double(plane.texels) / plane.tile;
    return {(ray.origin.x + d * ray.direction.x) * k, (ray.origin.z + d * ray.direction.z) * k};
}

// Measure of {c in [0, s) : floor(c / q) odd} (negative for s < 0): an antiderivative of the odd
// squares' indicator along one axis.
double odd_measure(double s, double q) {
    const double period = 2.0 * q;
    const double k = std::floor(s / period);
    return k * q + std::clamp(s - k * period - q, 0.0, q);
}

// Adds to `cuts` the y in (y0, y1) where f crosses a multiple of q, f being the projective
// function of y with f(y0) = f0, f(ym) = fm, f(y1) = f1: the cross ratio (y0, y1; ym, y) equals
// (f0, f1; fm, f).
void add_crossings(std::vector<double>& cuts, double y0, double ym, double y1, double f0, double fm, double f1, double q) {
    const double lo = std::min(f0, f1), hi = std::max(f0, f1);
    for (double k = std::floor(lo / q) + 1.0; k * q < hi; k += 1.0) {
        const double f = k * q;
        const double r = ((fm - f0) * (f - f1)) / ((fm - f1) * (f - f0));
        const double ratio = r * (ym - y1) / (ym - y0);  // (y - y1) / (y - y0)
        const double y = (y1 - ratio * y0) / (1.0 - ratio);
        if (y > y0 && y < y1) cuts.push_back(y);
    }
}

}  // namespace

double row_share(const TexturedPlane& plane, double s0, double s1, double t) {
    const double q = double(plane.square);
    const double odd_s = (odd_measure(s1, q) - odd_measure(s0, q)) / (s1 - s0);
    const bool odd_t = (static_cast<int64_t>(std::floor(t / q)) & 1) != 0;
    return odd_t ? 1.0 - odd_s : odd_s;  // colour 1 where exactly one of the two squares is odd
}

double pixel_share(const TexturedPlane& plane, const Camera& camera, Extent extent, uint32_t px, uint32_t py) {
    const glm::dvec3 forward = glm::normalize(camera.target - camera.eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, camera.up));
    if (std::abs(right.y) > 1e-12 || std::abs(right.z) > 1e-12)
        throw std::invalid_argument("textured floor: the camera's right axis must be the plane's x axis");
    const double x0 = px, x1 = px + 1.0, y0 = py, ym = py + 0.5, y1 = py + 1.0;
    const auto hit = [&](double x, double y) { return floor_hit(plane, reference_ray(camera, extent, x, y)); };
    const glm::dvec2 l0 = hit(x0, y0), lm = hit(x0, ym), l1 = hit(x0, y1);
    const glm::dvec2 r0 = hit(x1, y0), rm = hit(x1, ym), r1 = hit(x1, y1);
    const double q = double(plane.square);
    std::vector<double> cuts{y0, y1};
    add_crossings(cuts, y0, ym, y1, l0.y, lm.y, l1.y, q);  // t (the same at both sides)
    add_crossings(cuts, y0, ym, y1, l0.x, lm.x, l1.x, q);  // s at the left side
    add_crossings(cuts, y0, ym, y1, r0.x, rm.x, r1.x, q);  // s at the right side
    std::sort(cuts.begin(), cuts.end());
    const double node = 0.5 / std::sqrt(3.0);  // 2-point Gauss-Legendre on [-1/2, 1/2], weights 1/2
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        const double a = cuts[i], b = cuts[i + 1];
        for (double offset : {-node, node}) {
            const double y = 0.5 * (a + b) + offset * (b - a);
            const glm::dvec2 l = hit(x0, y), r = hit(x1, y);
            sum += 0.5 * (b - a) * row_share(plane, l.x, r.x, 0.5 * (l.y + r.y));
        }
    }
    return sum;
}

ReferenceImage make_floor_reference(const BenchScene& scene, Extent extent) {
    if (!scene.plane) throw std::invalid_argument("make_floor_reference: the scene has no textured floor");
    const TexturedPlane& plane = *scene.plane;
    const Material& material = plane.material;
    if (material.specular != glm::dvec3(0.0) || material.emission != glm::dvec3(0.0))
        throw std::invalid_argument("textured floor: the material must have no specular or emission");
    for (const Light& l : scene.lighting.lights)
        if (l.type != LightType::Directional)
            throw std::invalid_argument("textured floor: only directional lights (the shading must be one per floor)");
    const std::size_t n = std::size_t(extent.width) * extent.height;
    ReferenceImage ref{extent, std::vector<uint8_t>(3 * n), std::vector<double>(3 * n),
                       std::vector<PixelClass>(n, PixelClass::Interior)};
    const glm::dvec3 c0 = plane.linear(0), c1 = plane.linear(1);
    for (uint32_t y = 0; y < extent.height; ++y)
        for (uint32_t x = 0; x < extent.width; ++x) {
            const double share = pixel_share(plane, scene.camera, extent, x, y);
            const glm::dvec3 colour = (1.0 - share) * c0 + share * c1;  // the footprint's average, linear light
            Material m = material;  // the texel multiplies the ambient and diffuse colours
            m.ambient *= colour;
            m.diffuse *= colour;
            const Ray centre = reference_ray(scene.camera, extent, x + 0.5, y + 0.5);
            SurfacePoint p;
            p.position = centre.origin - centre.origin.y / centre.direction.y * centre.direction;
            p.normal = {0.0, 1.0, 0.0};
            p.to_viewer = -centre.direction;
            const glm::dvec3 value = glm::clamp(shade(m, scene.lighting, p), 0.0, 1.0);
            const std::size_t i = ref.index(x, y);
            for (int c = 0; c < 3; ++c) {
                ref.linear[3 * i + std::size_t(c)] = value[c];
                ref.rgb[3 * i + std::size_t(c)] = to_unorm8(value[c]);
            }
        }
    return ref;
}

}  // namespace lambert::bench
