// TextureCoordinateTest (assets/models/texture-coordinate-test), the glTF sample that exists to
// show whether a renderer reads TEXCOORD_0 the right way up and the right way round. Four quads,
// tinted yellow, red, blue and green by their base colour factors, each show one corner of a
// black-on-white texture whose labels read "Top Left", "Top Right", "Bottom Left" and "Bottom
// Right" where glTF's convention (u to the right, v down from the image's first row) puts them.
// The quads face -Z, so the model is seen from the back view.
//
// Expected values come from the file's own data, not from the renderer: for each pixel the
// reference camera ray is intersected with the quads' plane, the texture coordinate at the hit is
// interpolated from the triangle's vertices, and the texture's level 0 is averaged over the
// pixel's footprint (4x4 samples, bilinear, sRGB decoded by its formula). The rendered channel
// that the quad's tint keeps is compared with that expectation inside each label's box, where the
// texture is asymmetric (everything else on it, rulers and crosshairs, is mirror-symmetric): the
// correlation must be high, and higher by a margin than with the texture mirrored in u, in v, or
// both, which is what a renderer with a flipped coordinate would show.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "math/reference.hpp"
#include "math/reference_camera.hpp"
#include "scene/scene_source.hpp"
#include "support/gpu_fixture.hpp"

namespace lambert {
namespace {

using test::GpuTest;

constexpr Extent kSize{320, 320};

struct Label {
    const char* name;
    glm::dvec3 tint;  // the quad's baseColorFactor
    int channel;      // the channel the tint keeps brightest
    // The label's box on the 512x512 texture, in texels (x0, y0, x1, y1), a few texels of margin.
    std::array<int, 4> box;
};
const Label kLabels[] = {
    {"Top Left", {1.0, 1.0, 0.0}, 1, {40, 50, 120, 76}},
    {"Top Right", {1.0, 0.1, 0.0}, 0, {377, 49, 470, 75}},
    {"Bottom Left", {0.0, 0.2, 1.0}, 2, {40, 422, 110, 465}},
    {"Bottom Right", {0.0, 1.0, 0.0}, 1, {401, 422, 473, 469}},
};

// A textured triangle of a draw, in world space, with its texture coordinates.
struct UvTriangle {
    glm::dvec3 p[3];
    glm::dvec2 uv[3];
    const Label* label;
};

std::vector<UvTriangle> uv_triangles(const Scene& s) {
    std::vector<UvTriangle> out;
    for (const Draw& d : s.draws) {
        if (d.base_texture < 0) continue;
        const Label* label = nullptr;
        for (const Label& l : kLabels)
            if (glm::length(glm::dvec3(d.material.diffuse) - l.tint) < 1e-6) label = &l;
        EXPECT_NE(label, nullptr) << "a textured quad with an unexpected tint";
        const Mesh& m = s.meshes[d.mesh];
        for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3) {
            UvTriangle t{};
            t.label = label;
            for (int k = 0; k < 3; ++k) {
                const uint32_t v = m.indices[i + k];
                t.p[k] = glm::dvec3(d.model * glm::dvec4(glm::dvec3(m.positions[v]), 1.0));
                t.uv[k] = glm::dvec2(m.uvs[v]);
            }
            out.push_back(t);
        }
    }
    return out;
}

// The texture coordinate where `ray` meets a textured triangle, with the triangle's label.
struct UvHit {
    glm::dvec2 uv;
    const Label* label;
};
std::optional<UvHit> uv_at(const Ray& ray, const std::vector<UvTriangle>& tris) {
    for (const UvTriangle& t : tris) {
        const glm::dvec3 e1 = t.p[1] - t.p[0], e2 = t.p[2] - t.p[0];
        const glm::dvec3 q = glm::cross(ray.direction, e2);
        const double det = glm::dot(e1, q);
        if (std::abs(det) < 1e-12) continue;
        const glm::dvec3 s = ray.origin - t.p[0];
        const double a = glm::dot(s, q) / det;
        const glm::dvec3 r = glm::cross(s, e1);
        const double b = glm::dot(ray.direction, r) / det;
        if (a < 0 || b < 0 || a + b > 1 || glm::dot(e2, r) / det <= 0) continue;
        return UvHit{(1 - a - b) * t.uv[0] + a * t.uv[1] + b * t.uv[2], t.label};
    }
    return std::nullopt;
}

// IEC 61966-2-1's decoding, written out here rather than taken from the code under test.
double srgb_decode(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

// Linear luminance of the grey texture at (u, v): bilinear on level 0, clamped (the quads'
// coordinates stay inside [0, 1]).
double texel_linear(const RgbaImage& img, double u, double v) {
    const double x = u * img.width - 0.5, y = v * img.height - 0.5;
    const int i = int(std::floor(x)), j = int(std::floor(y));
    const double fx = x - i, fy = y - j;
    auto at = [&](int xi, int yi) {
        xi = std::clamp(xi, 0, int(img.width) - 1);
        yi = std::clamp(yi, 0, int(img.height) - 1);
        return srgb_decode(img.pixel(uint32_t(xi), uint32_t(yi))[0] / 255.0);
    };
    return (1 - fx) * (1 - fy) * at(i, j) + fx * (1 - fy) * at(i + 1, j) + (1 - fx) * fy * at(i, j + 1) +
           fx * fy * at(i + 1, j + 1);
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
    double ma = 0, mb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
    ma /= double(a.size());
    mb /= double(b.size());
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

class TextureCoordinates : public GpuTest {};

TEST_F(TextureCoordinates, TheSampleModelsLabelsReadTheRightWayRoundInTheirTints) {
    SceneFileOptions o;
    o.aspect = 1.0;
    o.camera.view = NamedView::Back;
    const Scene s = load_scene(std::string(LAMBERT_SOURCE_DIR) + "/assets/models/texture-coordinate-test/TextureCoordinateTest.gltf", o);
    ASSERT_EQ(s.images.size(), 1u);
    const RgbaImage& tex = *s.images[0].pixels;
    ASSERT_EQ(tex.width, 512u);
    const std::vector<UvTriangle> tris = uv_triangles(s);
    ASSERT_EQ(tris.size(), 8u);  // four textured quads; the untextured back plane is not among them
    const RgbaImage img = render(s, kSize);

    // Per label: the rendered channel and the expectation under the four readings of (u, v).
    struct Samples {
        std::vector<double> rendered;
        std::array<std::vector<double>, 4> expected;  // as is, u mirrored, v mirrored, both
        glm::dvec3 bright{0.0};                        // summed colour of the label box's white
        int bright_count = 0;
    };
    std::array<Samples, 4> per_label;
    for (uint32_t y = 0; y < kSize.height; ++y)
        for (uint32_t x = 0; x < kSize.width; ++x) {
            const std::optional<UvHit> centre = uv_at(reference_ray(s.camera, kSize, x + 0.5, y + 0.5), tris);
            if (!centre) continue;
            const Label& l = *centre->label;
            const int li = int(&l - kLabels);
            const double tx = centre->uv.x * tex.width, ty = centre->uv.y * tex.height;
            if (tx < l.box[0] || tx > l.box[2] || ty < l.box[1] || ty > l.box[3]) continue;
            // The quad's own range of u and v, for the mirrored readings.
            const double u0 = centre->uv.x < 0.5 ? 0.0 : 0.6, v0 = centre->uv.y < 0.5 ? 0.0 : 0.6;
            std::array<double, 4> sum{};
            int n = 0;
            for (int sy = 0; sy < 4; ++sy)
                for (int sx = 0; sx < 4; ++sx) {
                    const std::optional<UvHit> h =
                        uv_at(reference_ray(s.camera, kSize, x + (sx + 0.5) / 4, y + (sy + 0.5) / 4), tris);
                    if (!h || h->label != centre->label) continue;
                    const double mu = 2 * u0 + 0.4 - h->uv.x, mv = 2 * v0 + 0.4 - h->uv.y;
                    sum[0] += texel_linear(tex, h->uv.x, h->uv.y);
                    sum[1] += texel_linear(tex, mu, h->uv.y);
                    sum[2] += texel_linear(tex, h->uv.x, mv);
                    sum[3] += texel_linear(tex, mu, mv);
                    ++n;
                }
            if (n < 16) continue;  // a pixel on a quad's edge
            Samples& smp = per_label[li];
            smp.rendered.push_back(img.pixel(x, y)[l.channel]);
            for (int k = 0; k < 4; ++k) smp.expected[k].push_back(sum[k] / n);
            if (sum[0] / n > 0.95) {
                smp.bright += glm::dvec3(img.pixel(x, y)[0], img.pixel(x, y)[1], img.pixel(x, y)[2]);
                ++smp.bright_count;
            }
        }

    for (int li = 0; li < 4; ++li) {
        const Label& l = kLabels[li];
        const Samples& smp = per_label[li];
        std::array<double, 4> r{};
        for (int k = 0; k < 4; ++k) r[k] = pearson(smp.rendered, smp.expected[k]);
        const glm::dvec3 white = smp.bright_count ? smp.bright / double(smp.bright_count) : glm::dvec3(0.0);
        std::printf("[texcoord] %-12s %4zu pixels: correlation %.3f as is, %.3f u mirrored, %.3f v mirrored, %.3f both; "
                    "white is (%.0f, %.0f, %.0f)\n",
                    l.name, smp.rendered.size(), r[0], r[1], r[2], r[3], white.r, white.g, white.b);
        ASSERT_GE(smp.rendered.size(), 150u) << l.name;
        EXPECT_GE(r[0], 0.8) << l.name;
        for (int k = 1; k < 4; ++k) EXPECT_GE(r[0], r[k] + 0.3) << l.name << ": reading " << k;
        // The label's white shows the tint: the kept channels bright, the others dark.
        for (int ch = 0; ch < 3; ++ch) {
            if (l.tint[ch] >= 0.99) {
                EXPECT_GT(white[ch], 60.0) << l.name << " channel " << ch;
            } else if (l.tint[ch] == 0.0) {
                EXPECT_LT(white[ch], 3.0) << l.name << " channel " << ch;
            }
        }
    }
}

}  // namespace
}  // namespace lambert
