// Real models from other people, rendered on the GPU with validation on: each one decodes, is
// lit (not flat ambient), and no covered pixel is darker than its ambient floor (a NaN normal or
// colour would store 0 there). Box.gltf is compared with an analytic ray cast of its cube.
#include <algorithm>
#include <filesystem>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "math/reference.hpp"
#include "math/reference_camera.hpp"
#include "scene/scene_source.hpp"
#include "support/gpu_fixture.hpp"

namespace lambert {
namespace {

using test::GpuTest;
namespace fs = std::filesystem;

constexpr Extent kSize{200, 150};
const fs::path kModels = fs::path(LAMBERT_SOURCE_DIR) / "assets" / "models";

struct ModelCase {
    const char* path;
};

class Models : public GpuTest, public ::testing::WithParamInterface<ModelCase> {};

// Twice: with the model's own materials, and with every material replaced by one colour whose
// channels are all > 0, so that the floor is never 0 (OBJ files often say Ka 0 0 0, and then no
// pixel of their own materials could be too dark).
TEST_P(Models, RendersLitWithNoPixelBelowTheAmbientFloor) {
    SceneFileOptions options;
    options.aspect = kSize.aspect();
    const Scene own = load_scene((kModels / GetParam().path).string(), options);
    Scene recoloured = own;
    for (Draw& d : recoloured.draws) d.material = Material::colored({0.7, 0.6, 0.5});
    for (const Scene* scene : {static_cast<const Scene*>(&own), static_cast<const Scene*>(&recoloured)}) {
        SCOPED_TRACE(scene == &own ? "the model's materials" : "one colour for every draw");
        const RgbaImage img = render(*scene, kSize);
        // Darkest value each channel of any surface may have: emission plus ambient colour times
        // the scene's ambient, the smallest over the draws, channel by channel (a single floor
        // over all channels would be 0 for a colour with a zero channel, such as the Box's red).
        glm::dvec3 floor(1.0);
        for (const Draw& d : scene->draws)
            floor = glm::min(floor, d.material.emission + d.material.ambient * scene->lighting.ambient);
        const uint8_t bg[3] = {to_unorm8(scene->background.r), to_unorm8(scene->background.g), to_unorm8(scene->background.b)};
        // Brightest value ambient light alone could give.
        double ambient_top = 0.0;
        for (const Draw& d : scene->draws)
            for (int c = 0; c < 3; ++c) ambient_top = std::max(ambient_top, d.material.diffuse[c] * scene->lighting.ambient[c]);
        int covered = 0, below_floor = 0, brightest = 0;
        for (uint32_t y = 0; y < kSize.height; ++y)
            for (uint32_t x = 0; x < kSize.width; ++x) {
                const uint8_t* p = img.pixel(x, y);
                if (p[0] == bg[0] && p[1] == bg[1] && p[2] == bg[2]) continue;
                ++covered;
                brightest = std::max<int>(brightest, std::max({p[0], p[1], p[2]}));
                for (int c = 0; c < 3; ++c) below_floor += p[c] + 1 < to_unorm8(floor[c]);
            }
        EXPECT_GT(covered, 200) << "the model should fill part of the image";
        EXPECT_GT(brightest, int(to_unorm8(ambient_top)) + 10) << "lit by a directional light, not flat ambient";
        if (scene == &recoloured) {
            EXPECT_GT(std::min({floor.r, floor.g, floor.b}), 0.05) << "a floor of 0 could not fail";
        }
        EXPECT_EQ(below_floor, 0) << "floor " << floor.r << " " << floor.g << " " << floor.b;
    }
}

INSTANTIATE_TEST_SUITE_P(Assets, Models,
                         ::testing::Values(ModelCase{"box/Box.gltf"}, ModelCase{"box/Box.glb"},
                                           ModelCase{"box-interleaved/BoxInterleaved.gltf"},
                                           ModelCase{"suzanne/Suzanne.gltf"}, ModelCase{"simple-meshes/SimpleMeshes.gltf"},
                                           ModelCase{"two-sided-plane/TwoSidedPlane.gltf"},
                                           ModelCase{"simple-sparse-accessor/SimpleSparseAccessor.gltf"},
                                           ModelCase{"spot-obj/spot.obj"}, ModelCase{"obj-edge/cube.obj"},
                                           ModelCase{"obj-edge/cornell_box.obj"}, ModelCase{"obj-edge/trimesh_polygonfaces.obj"},
                                           ModelCase{"obj-edge/trimesh_negative_indices.obj"},
                                           ModelCase{"obj-edge/catmark_torus_creases0.obj"}),
                         [](const auto& param) {
                             std::string n = param.param.path;
                             for (char& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });

// Ray against the cube [-0.5, 0.5]^3 under `model` (slab method, in double): the world normal
// of the face hit, by the inverse transpose.
std::optional<glm::dvec3> hit_box(const Ray& ray, const glm::dmat4& model) {
    const glm::dmat4 inv = glm::inverse(model);
    const glm::dvec3 o(inv * glm::dvec4(ray.origin, 1.0)), d(inv * glm::dvec4(ray.direction, 0.0));
    double t0 = -1e300, t1 = 1e300;
    int axis = -1;
    double sign = 0;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {
            if (std::abs(o[a]) > 0.5) return std::nullopt;
            continue;
        }
        double ta = (-0.5 - o[a]) / d[a], tb = (0.5 - o[a]) / d[a];
        double s = -1.0;
        if (ta > tb) {
            std::swap(ta, tb);
            s = 1.0;
        }
        if (ta > t0) {
            t0 = ta;
            axis = a;
            sign = s;
        }
        t1 = std::min(t1, tb);
    }
    if (t0 > t1 || t0 <= 0.0 || axis < 0) return std::nullopt;
    glm::dvec3 n(0.0);
    n[axis] = sign;
    return glm::normalize(glm::transpose(glm::inverse(glm::dmat3(model))) * n);
}

TEST_F(GpuTest, BoxMatchesTheAnalyticReference) {
    SceneFileOptions options;
    options.aspect = kSize.aspect();
    const Scene scene = load_scene((kModels / "box" / "Box.gltf").string(), options);
    const RgbaImage img = render(scene, kSize);
    // From the file itself, read independently of the importer: node 0's matrix (a quarter
    // turn about x, column-major) over node 1's mesh, the unit cube, coloured 0.8, 0, 0.
    const double m[16] = {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1};
    const glm::dmat4 model = glm::make_mat4(m);
    const glm::dvec3 color(0.800000011920929, 0.0, 0.0);
    int interior = 0, worst = 0;
    for (int y = 2; y < int(kSize.height) - 2; ++y)
        for (int x = 2; x < int(kSize.width) - 2; ++x) {
            // Interior of a face: the 5x5 neighbourhood hits the same face normal.
            const auto centre = hit_box(reference_ray(scene.camera, kSize, x + 0.5, y + 0.5), model);
            if (!centre) continue;
            bool same = true;
            for (int dy = -2; dy <= 2 && same; ++dy)
                for (int dx = -2; dx <= 2 && same; ++dx) {
                    const auto h = hit_box(reference_ray(scene.camera, kSize, x + dx + 0.5, y + dy + 0.5), model);
                    same = h && glm::dot(*h, *centre) > 0.999999;
                }
            if (!same) continue;
            const glm::dvec3 v = shade(color, scene.lighting.ambient, scene.lighting.lights, *centre);
            const uint8_t* p = img.pixel(x, y);
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(p[c]) - int(to_unorm8(v[c]))));
            ++interior;
        }
    EXPECT_GT(interior, 2000);
    EXPECT_LE(worst, 1);
}

}  // namespace
}  // namespace lambert
