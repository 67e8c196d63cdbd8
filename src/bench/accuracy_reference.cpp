#include "bench/accuracy_reference.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "bench/accuracy_footprint.hpp"
#include "math/raycast.hpp"
#include "math/reference.hpp"
#include "math/reference_camera.hpp"

namespace lambert::bench {
namespace {

struct Sample {
    int id = -1;             // surface hit: 8 * object + box face; -1 for the background
    glm::dvec3 value{0.0};   // clamped to [0, 1] per channel
};

Sample cast(const BenchScene& scene, const Ray& ray) {
    Sample best;
    double best_t = 0.0;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const BenchObject& o = scene.objects[i];
        const std::optional<RayHit> hit =
            o.shape == Shape::Ellipsoid ? intersect_ellipsoid(ray, o.model) : intersect_box(ray, o.model);
        if (!hit || (best.id >= 0 && hit->t >= best_t)) continue;
        best_t = hit->t;
        best.id = int(8 * i) + hit->face;
        SurfacePoint p;
        p.position = ray.origin + hit->t * ray.direction;
        p.normal = hit->normal;
        p.to_viewer = scene.lighting.viewer == ViewerModel::Local ? glm::normalize(scene.camera.eye - p.position)
                                                                  : glm::normalize(scene.camera.eye - scene.camera.target);
        best.value = glm::clamp(shade(o.material, scene.lighting, p), 0.0, 1.0);
    }
    if (best.id < 0) best.value = glm::clamp(scene.background, 0.0, 1.0);
    return best;
}

// Deterministic jitter in [0, 1) for sample `k` of pixel `p` (splitmix64).
double jitter(uint64_t p, uint64_t k) {
    uint64_t z = p * 0x9E3779B97F4A7C15ull + k * 0xBF58476D1CE4E5B9ull + 0x94D049BB133111EBull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return double(z >> 11) * 0x1.0p-53;
}

}  // namespace

ReferenceImage make_reference(const BenchScene& scene, Extent extent, int supersampling) {
    if (supersampling < 4) throw std::invalid_argument("make_reference: supersampling must be at least 4");
    if (scene.plane) return make_floor_reference(scene, extent);
    const uint32_t w = extent.width, h = extent.height;
    const std::size_t n = std::size_t(w) * h;
    ReferenceImage ref{extent, std::vector<uint8_t>(3 * n), std::vector<double>(3 * n),
                       std::vector<PixelClass>(n, PixelClass::Background)};

    std::vector<Sample> centre(n);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            centre[ref.index(x, y)] = cast(scene, reference_ray(scene.camera, extent, x + 0.5, y + 0.5));

    // Pixels whose centre differs from a 4-neighbour's, then everything within 2 of them.
    std::vector<uint8_t> differs(n, 0), candidate(n, 0);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const int id = centre[ref.index(x, y)].id;
            differs[ref.index(x, y)] = (x > 0 && centre[ref.index(x - 1, y)].id != id) ||
                                       (x + 1 < w && centre[ref.index(x + 1, y)].id != id) ||
                                       (y > 0 && centre[ref.index(x, y - 1)].id != id) ||
                                       (y + 1 < h && centre[ref.index(x, y + 1)].id != id);
        }
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            if (!differs[ref.index(x, y)]) continue;
            for (uint32_t yy = y >= 2 ? y - 2 : 0; yy <= std::min(h - 1, y + 2); ++yy)
                for (uint32_t xx = x >= 2 ? x - 2 : 0; xx <= std::min(w - 1, x + 2); ++xx) candidate[ref.index(xx, yy)] = 1;
        }

    const int ss = supersampling;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const std::size_t i = ref.index(x, y);
            glm::dvec3 value = centre[i].value;
            bool edge = differs[i] != 0;
            if (candidate[i]) {
                glm::dvec3 sum(0.0);
                for (int k = 0; k < ss * ss; ++k) {
                    const double sx = (k % ss + jitter(i, uint64_t(2 * k))) / ss;
                    const double sy = (k / ss + jitter(i, uint64_t(2 * k + 1))) / ss;
                    const Sample s = cast(scene, reference_ray(scene.camera, extent, x + sx, y + sy));
                    edge = edge || s.id != centre[i].id;
                    sum += s.value;
                }
                if (edge) value = sum / double(ss * ss);
            }
            ref.cls[i] = edge ? PixelClass::Edge : centre[i].id >= 0 ? PixelClass::Interior : PixelClass::Background;
            for (int c = 0; c < 3; ++c) {
                ref.linear[3 * i + std::size_t(c)] = value[c];
                ref.rgb[3 * i + std::size_t(c)] = to_unorm8(value[c]);
            }
        }
    return ref;
}

}  // namespace lambert::bench
