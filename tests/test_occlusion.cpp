// Occlusion on the GPU against the ray-cast reference: the nearest surface along each pixel's
// ray is what the image shows, whichever order the objects are drawn in. This holds under any
// depth convention (0 or 1 at the near plane), so it checks the depth test, depth writes and the
// depth clear without depending on which convention the renderer uses.
#include <cstdio>
#include <optional>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "math/raycast.hpp"
#include "math/reference_camera.hpp"
#include "scene/procedural.hpp"
#include "support/gpu_fixture.hpp"

namespace lambert {
namespace {

using test::GpuTest;

constexpr Extent kSize{160, 120};

glm::dmat4 sphere_at(glm::dvec3 centre, double radius) {
    return glm::scale(glm::translate(glm::dmat4(1.0), centre), glm::dvec3(radius));
}

// A red sphere in front of a larger green one that it partly hides, and a blue one that cuts
// through the green one (their intersection is a curve in depth, not a silhouette).
Scene spheres(bool far_first) {
    Scene s;
    s.meshes.push_back(make_sphere(64, 32));
    std::vector<Draw> draws = {
        {0, sphere_at({-0.5, 0.0, 1.0}, 0.8), Material::colored({0.9, 0.1, 0.1}), false},
        {0, sphere_at({0.4, 0.1, -1.0}, 1.3), Material::colored({0.1, 0.9, 0.1}), false},
        {0, sphere_at({1.3, -0.6, -0.3}, 0.7), Material::colored({0.1, 0.1, 0.9}), false},
    };
    if (far_first) std::swap(draws[0], draws[1]);
    s.draws = draws;
    s.lighting.ambient = glm::dvec3(0.4);
    s.lighting.lights.push_back(Light::directional({0.2, 0.3, 1.0}, {0.6, 0.6, 0.6}));
    s.camera.eye = {0.0, 0.0, 6.0};
    s.camera.z_near = 1.0;
    s.camera.z_far = 20.0;
    s.background = {0.0, 0.0, 0.0};
    return s;
}

// Index of the draw nearest along the ray, or -1.
int nearest(const Scene& s, const Ray& ray) {
    int best = -1;
    double best_t = 0.0;
    for (std::size_t i = 0; i < s.draws.size(); ++i) {
        const std::optional<RayHit> h = intersect_ellipsoid(ray, s.draws[i].model);
        if (h && (best < 0 || h->t < best_t)) {
            best = int(i);
            best_t = h->t;
        }
    }
    return best;
}

// The material channel that dominates a pixel: 0 red, 1 green, 2 blue, -1 background.
int dominant(const uint8_t* p) {
    if (p[0] == 0 && p[1] == 0 && p[2] == 0) return -1;
    return p[0] > p[1] && p[0] > p[2] ? 0 : p[1] > p[2] ? 1 : 2;
}

TEST_F(GpuTest, TheNearestSurfaceWinsInEitherDrawOrder) {
    for (const bool far_first : {false, true}) {
        SCOPED_TRACE(far_first ? "far sphere drawn first" : "near sphere drawn first");
        const Scene s = spheres(far_first);
        const RgbaImage img = render(s, kSize);
        int compared = 0, wrong = 0, hidden = 0;
        for (int y = 2; y < int(kSize.height) - 2; ++y)
            for (int x = 2; x < int(kSize.width) - 2; ++x) {
                // Only pixels whose 5x5 neighbourhood sees the same draw (silhouettes and the
                // intersection curve, where tessellation moves the boundary, are left out).
                const int id = nearest(s, reference_ray(s.camera, kSize, x + 0.5, y + 0.5));
                bool same = true;
                for (int dy = -2; dy <= 2 && same; ++dy)
                    for (int dx = -2; dx <= 2 && same; ++dx)
                        same = nearest(s, reference_ray(s.camera, kSize, x + dx + 0.5, y + dy + 0.5)) == id;
                if (!same) continue;
                ++compared;
                const int expected = id < 0 ? -1 : s.draws[std::size_t(id)].material.diffuse.r > 0.5 ? 0
                                                 : s.draws[std::size_t(id)].material.diffuse.g > 0.5 ? 1
                                                                                                     : 2;
                wrong += dominant(img.pixel(uint32_t(x), uint32_t(y))) != expected;
                // Pixels where a farther sphere lies behind the visible one: what occlusion decides.
                const Ray r = reference_ray(s.camera, kSize, x + 0.5, y + 0.5);
                int hits = 0;
                for (const Draw& d : s.draws) hits += intersect_ellipsoid(r, d.model).has_value();
                hidden += hits > 1;
            }
        std::printf("[occlusion] %s: %d pixels compared, %d with a hidden surface behind, %d wrong\n",
                    far_first ? "far first" : "near first", compared, hidden, wrong);
        EXPECT_GT(compared, 10000);
        EXPECT_GT(hidden, 600);
        EXPECT_EQ(wrong, 0);
    }
}

}  // namespace
}  // namespace lambert
