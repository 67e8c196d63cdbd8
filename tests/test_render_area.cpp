// The render area (render/render_area.hpp, Renderer::set_render_area_restriction): the covered
// rectangle on its own (every projected point of a box inside it, nothing when the near plane
// cuts the box), then on the GPU: sequences of frames in which the drawn rectangle moves, grows,
// shrinks, empties and fills the image, with the clear values changing between frames, must give
// byte-identical colour, depth and normals with the restriction on and off, with 1 and 4 samples
// per pixel, 8-bit and float colour, opaque and transparent backgrounds.
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "render/offscreen_target.hpp"
#include "render/render_area.hpp"
#include "render/renderer.hpp"
#include "scene/procedural.hpp"
#include "support/clip_space.hpp"
#include "support/gpu_fixture.hpp"

namespace lambert {
namespace {

using test::at;

constexpr Extent kExtent{96, 64};

glm::dmat4 clip_of(const Camera& c, const glm::dmat4& model, Extent e = kExtent) { return test::clip_of(c, model, e); }

VkExtent2D vk_extent(Extent e) { return {e.width, e.height}; }

TEST(RenderAreaTest, EveryProjectedPointOfTheBoxIsInside) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
    const Camera c = test::forward_camera();
    const VkExtent2D e = vk_extent(kExtent);
    int inside_image = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const glm::dvec3 lo(u(rng) * 4.0, u(rng) * 3.0, -2.0 - 10.0 * unit(rng));
        const MeshBox box{lo, lo + glm::dvec3(0.05 + unit(rng), 0.05 + unit(rng), 0.05 + unit(rng))};
        glm::dmat4 model = glm::rotate(glm::dmat4(1.0), 3.0 * u(rng), glm::normalize(glm::dvec3(u(rng), u(rng), 1.0)));
        model = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, box.lo.z)) * model *
                glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -box.lo.z));
        const glm::dmat4 clip = clip_of(c, model);
        const std::optional<PixelRect> r = covered_rect(box, clip, e);
        if (!beyond_near_plane(box, clip)) {
            EXPECT_FALSE(r.has_value());
            continue;
        }
        ASSERT_TRUE(r.has_value());
        double px_lo = INFINITY, px_hi = -INFINITY, py_lo = INFINITY, py_hi = -INFINITY;
        for (int k = 0; k < 200; ++k) {
            const glm::dvec3 t(k < 8 ? double(k & 1) : unit(rng), k < 8 ? double((k >> 1) & 1) : unit(rng),
                               k < 8 ? double((k >> 2) & 1) : unit(rng));
            const glm::dvec4 p = clip * glm::dvec4(box.lo + t * (box.hi - box.lo), 1.0);
            const double x = (p.x / p.w + 1.0) * 0.5 * e.width, y = (p.y / p.w + 1.0) * 0.5 * e.height;
            px_lo = std::min(px_lo, x), px_hi = std::max(px_hi, x), py_lo = std::min(py_lo, y), py_hi = std::max(py_hi, y);
            // A sample point at (x, y) lies in pixel (floor x, floor y): one pixel of slack either way.
            for (double dx : {-1.0, 1.0})
                for (double dy : {-1.0, 1.0}) {
                    const double sx = std::floor(x + dx), sy = std::floor(y + dy);
                    if (sx < 0 || sy < 0 || sx >= e.width || sy >= e.height) continue;
                    EXPECT_TRUE(sx >= r->x0 && sx < r->x1 && sy >= r->y0 && sy < r->y1)
                        << "pixel " << sx << "," << sy << " outside " << r->x0 << ".." << r->x1 << " x " << r->y0 << ".."
                        << r->y1;
                }
        }
        // Not much wider than the projected box: the corners decide, widened by 2 pixels.
        if (!r->empty() && r->x0 > 0 && r->x1 < e.width && r->y0 > 0 && r->y1 < e.height) {
            ++inside_image;
            EXPECT_LE(double(r->x1 - r->x0), px_hi - px_lo + 6.0);
            EXPECT_LE(double(r->y1 - r->y0), py_hi - py_lo + 6.0);
        }
    }
    EXPECT_GT(inside_image, 20);
}

TEST(RenderAreaTest, NearPlaneNaNsAndBoxesBesideTheImage) {
    const Camera c = test::forward_camera();
    const VkExtent2D e = vk_extent(kExtent);
    const MeshBox unit{glm::dvec3(-1.0), glm::dvec3(1.0)};
    EXPECT_FALSE(covered_rect(unit, clip_of(c, at({0, 0, -1.05})), e).has_value());  // the near plane cuts it
    EXPECT_FALSE(covered_rect(unit, clip_of(c, at({0, 0, 5})), e).has_value());      // behind the eye
    EXPECT_FALSE(covered_rect(MeshBox{}, clip_of(c, at({0, 0, -10})), e).has_value());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(covered_rect(unit, clip_of(c, at({nan, 0, -10})), e).has_value());
    const std::optional<PixelRect> beside = covered_rect(unit, clip_of(c, at({100, 0, -10})), e);
    ASSERT_TRUE(beside.has_value());
    EXPECT_TRUE(beside->empty());
    const std::optional<PixelRect> centre = covered_rect(unit, clip_of(c, at({0, 0, -20})), e);
    ASSERT_TRUE(centre.has_value());
    EXPECT_GT(centre->x0, 30u);
    EXPECT_LT(centre->x1, 66u);
    EXPECT_EQ(join(PixelRect{}, *centre), *centre);
    EXPECT_EQ(join(PixelRect{1, 2, 3, 4}, PixelRect{2, 0, 5, 3}), (PixelRect{1, 0, 5, 4}));
}

// A sphere and a cube that move from frame to frame: the drawn rectangle moves, empties (both
// beside the image), reaches the near plane (the whole image) and comes back.
Scene moving_scene() {
    Scene s;
    s.name = "render-area";
    s.camera = test::forward_camera();
    s.background = glm::dvec3(0.25, 0.5, 0.75);
    s.lighting.ambient = glm::dvec3(0.2);
    s.lighting.lights.push_back(Light::directional(glm::dvec3(0.3, 0.5, 1.0), glm::dvec3(0.8)));
    s.meshes.push_back(make_sphere(24, 12));
    s.meshes.push_back(make_cube());
    s.draws.push_back(Draw{0, at({0, 0, -10}), Material::colored({0.9, 0.2, 0.2}), false});
    s.draws.push_back(Draw{1, at({2, 1, -12}, 0.7), Material::colored({0.2, 0.9, 0.2}), false});
    return s;
}

struct Step {
    glm::dvec3 sphere, cube;
    bool transparent = false;
};

const Step kSteps[] = {
    {{0, 0, -10}, {2, 1, -12}},
    {{-3, -1, -10}, {2, 1, -12}},        // the sphere moves left: the old rectangle must be cleared
    {{-3, -1, -10}, {2, 1, -12}},        // a frame like the last
    {{100, 0, -10}, {100, 0, -12}},      // both beside the image: nothing drawn
    {{1, 0.5, -10}, {-1, -1, -8}},
    {{0, 0, -1.05}, {-1, -1, -8}},       // the near plane cuts the sphere: the whole image
    {{2, -1, -9}, {-1, -1, -8}},
    {{2, -1, -9}, {-1, -1, -8}, true},   // the clear colour changes: the whole image
    {{-2, 1, -9}, {-1, 1, -8}, true},
    {{-2, 1, -9}, {-1, 1, -8}, false},  // and back
};

struct Config {
    VkSampleCountFlagBits samples;
    ColorPrecision color;
    bool depth, normals;
};

class RenderAreaGpuTest : public test::GpuTest, public ::testing::WithParamInterface<Config> {};

TEST_P(RenderAreaGpuTest, SamePixelsDepthAndNormalsAsTheWholeImage) {
    const Config cfg = GetParam();
    const TargetFormat format = FrameImages::format_of(cfg.color, cfg.samples, cfg.normals);
    Scene scene = moving_scene();
    Renderer restricted(context(), format), whole(context(), format);
    restricted.set_scene(scene);
    whole.set_scene(scene);
    whole.set_render_area_restriction(false);
    OffscreenTarget a(context(), kExtent, 1, cfg.samples, cfg.color, cfg.depth, cfg.normals);
    OffscreenTarget b(context(), kExtent, 1, cfg.samples, cfg.color, cfg.depth, cfg.normals);
    FrameLoop loop_a(context(), a), loop_b(context(), b);
    const std::size_t n = std::size_t(kExtent.width) * kExtent.height;
    const std::size_t color_bytes = n * (cfg.color == ColorPrecision::Float32 ? 16 : 4);
    int restricted_frames = 0;
    for (std::size_t k = 0; k < std::size(kSteps); ++k) {
        SCOPED_TRACE("frame " + std::to_string(k));
        const Step& st = kSteps[k];
        scene.draws[0].model = at(st.sphere);
        scene.draws[1].model = at(st.cube, 0.7);
        for (Renderer* r : {&restricted, &whole}) {
            r->set_transparent(st.transparent);
            r->set_scene(scene);  // the moved draws (the pipeline is reused)
        }
        loop_a.render(restricted, scene.camera);
        loop_b.render(whole, scene.camera);
        const PixelRect area = restricted.render_area();
        // The whole image on the first frame, where the near plane cuts a box, on the frame after
        // (which must clear what that one drew) and where the clear colour changes.
        const bool whole_expected = k == 0 || k == 5 || k == 6 || k == 7 || k == 9;
        EXPECT_EQ(area == full_rect(vk_extent(kExtent)), whole_expected);
        if (!whole_expected) ++restricted_frames;
        EXPECT_EQ(whole.render_area(), full_rect(vk_extent(kExtent)));
        const void* pa = cfg.color == ColorPrecision::Float32 ? static_cast<const void*>(a.pixels_float(0).data)
                                                              : static_cast<const void*>(a.pixels(0).data);
        const void* pb = cfg.color == ColorPrecision::Float32 ? static_cast<const void*>(b.pixels_float(0).data)
                                                              : static_cast<const void*>(b.pixels(0).data);
        EXPECT_EQ(std::memcmp(pa, pb, color_bytes), 0) << "colour differs; area " << area.x0 << ".." << area.x1 << " x "
                                                        << area.y0 << ".." << area.y1;
        if (cfg.depth) {
            EXPECT_EQ(std::memcmp(a.depth_distances(0), b.depth_distances(0), n * sizeof(float)), 0) << "depth";
        }
        if (cfg.normals) {
            EXPECT_EQ(std::memcmp(a.normals(0), b.normals(0), n * 4 * sizeof(float)), 0) << "normals";
        }
    }
    EXPECT_EQ(restricted_frames, 5);
}

INSTANTIATE_TEST_SUITE_P(Targets, RenderAreaGpuTest,
                         ::testing::Values(Config{VK_SAMPLE_COUNT_1_BIT, ColorPrecision::Unorm8, false, false},
                                           Config{VK_SAMPLE_COUNT_4_BIT, ColorPrecision::Unorm8, false, false},
                                           Config{VK_SAMPLE_COUNT_1_BIT, ColorPrecision::Float32, true, true},
                                           Config{VK_SAMPLE_COUNT_4_BIT, ColorPrecision::Unorm8, true, true}));

}  // namespace
}  // namespace lambert
