// The GL fixed-function reference (support/gl_fixed_function.hpp) checked on its own, without
// lambert's renderer: a plate of 7 x 7 vertices with known, deliberately varied normals, lit by
// each kind of light, against lambert::shade() in double at its vertices. The interior vertices
// are placed exactly on pixel centres, where Gouraud shading equals the vertex colour, so each
// of those pixels must be round(255 * clamp(shade)) within 1. One test per term of the model.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include "math/camera.hpp"
#include "math/reference.hpp"
#include "support/gl_fixed_function.hpp"

namespace lambert {
namespace {

using test::render_fixed_function;

constexpr uint32_t kWidth = 64, kHeight = 48;
constexpr int kGrid = 7;  // vertices per side; the outer ring only keeps the checked ones inside
int grid_px(int i) { return 4 + 9 * i; }
int grid_py(int j) { return 3 + 7 * j; }

constexpr glm::dvec3 kBackground{0.0, 0.0, 0.0};

Camera plate_camera() {
    Camera c;
    c.eye = {0.6, 0.9, 4.0};
    c.target = {0.1, 0.0, 0.0};
    c.fov_y_degrees = 50.0;
    return c;
}

// The plate in world space: the point under each pixel centre of the grid on the plane through
// the origin with normal kPlaneNormal, and a normal tilted from it by up to ~40 degrees.
const glm::dvec3 kPlaneNormal = glm::normalize(glm::dvec3(0.15, 0.25, 1.0));

struct Plate {
    std::vector<glm::dvec3> position;  // world space, per vertex (j * kGrid + i)
    std::vector<glm::dvec3> normal;    // unit, world space, towards the camera's side
};

Plate make_plate(const Camera& cam) {
    const glm::dvec3 f = glm::normalize(cam.target - cam.eye);
    const glm::dvec3 s = glm::normalize(glm::cross(f, cam.up));
    const glm::dvec3 u = glm::cross(s, f);
    const double t = std::tan(cam.fov_y_degrees * std::numbers::pi / 360.0);
    const double aspect = double(kWidth) / kHeight;
    const glm::dvec3 ta = glm::normalize(glm::cross(kPlaneNormal, glm::dvec3(0.0, 1.0, 0.0)));
    const glm::dvec3 tb = glm::cross(kPlaneNormal, ta);
    Plate p;
    for (int j = 0; j < kGrid; ++j)
        for (int i = 0; i < kGrid; ++i) {
            const double nx = 2.0 * (grid_px(i) + 0.5) / kWidth - 1.0;
            const double ny = 1.0 - 2.0 * (grid_py(j) + 0.5) / kHeight;  // row 0 at the top
            const glm::dvec3 dir = f + t * (nx * aspect * s + ny * u);
            const double k = glm::dot(kPlaneNormal, -cam.eye) / glm::dot(kPlaneNormal, dir);
            p.position.push_back(cam.eye + k * dir);
            const double a = 0.8 * std::sin(1.7 * i + 0.4 * j), b = 0.8 * std::cos(0.9 * j - 1.1 * i);
            p.normal.push_back(glm::normalize(kPlaneNormal + a * ta + b * tb));
        }
    return p;
}

// Rotated, non-uniformly scaled and moved: GL_NORMALIZE and the inverse transpose matter, and a
// light specified under the wrong modelview lands elsewhere.
glm::dmat4 plate_model(bool mirrored) {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), {0.3, -0.2, 0.1});
    m = glm::rotate(m, 0.6, glm::normalize(glm::dvec3(1.0, 2.0, 0.5)));
    return glm::scale(m, {mirrored ? -1.7 : 1.7, 0.6, 1.2});
}

enum class Facing { Front, Back };

// The scene: the plate as one mesh under plate_model(). Facing::Back: the normals point away
// from the camera and the triangles are clockwise on screen (a back face, seen double-sided).
Scene plate_scene(const Plate& plate, const Material& material, const Lighting& lighting, bool mirrored = false,
                  Facing facing = Facing::Front, bool double_sided = false) {
    Scene s;
    s.camera = plate_camera();
    s.background = kBackground;
    s.lighting = lighting;
    const glm::dmat4 model = plate_model(mirrored);
    const glm::dmat4 inv = glm::inverse(model);
    const glm::dmat3 mt = glm::transpose(glm::dmat3(model));
    Mesh mesh;
    mesh.name = "plate";
    for (std::size_t k = 0; k < plate.position.size(); ++k) {
        mesh.positions.push_back(glm::vec3(inv * glm::dvec4(plate.position[k], 1.0)));
        // n_world ~ inverse transpose * n_model  <=>  n_model ~ transpose(M) * n_world
        const glm::dvec3 n = facing == Facing::Front ? plate.normal[k] : -plate.normal[k];
        mesh.normals.push_back(glm::vec3(glm::normalize(mt * n)));
    }
    // Counter-clockwise on screen: top-left, bottom-left, bottom-right and top-left, bottom-right,
    // top-right. A mirrored model reverses the screen winding of the model's front faces, and a
    // back face is clockwise: either one flips the order, both cancel.
    const bool reverse = mirrored != (facing == Facing::Back);
    auto v = [](int i, int j) { return uint32_t(j * kGrid + i); };
    for (int j = 0; j + 1 < kGrid; ++j)
        for (int i = 0; i + 1 < kGrid; ++i) {
            const uint32_t tri[2][3] = {{v(i, j), v(i, j + 1), v(i + 1, j + 1)}, {v(i, j), v(i + 1, j + 1), v(i + 1, j)}};
            for (const auto& t : tri) {
                mesh.indices.push_back(t[0]);
                mesh.indices.insert(mesh.indices.end(), reverse ? std::initializer_list<uint32_t>{t[2], t[1]}
                                                                : std::initializer_list<uint32_t>{t[1], t[2]});
            }
        }
    s.meshes.push_back(std::move(mesh));
    Draw d;
    d.mesh = 0;
    d.model = model;
    d.material = material;
    d.double_sided = double_sided;
    s.draws.push_back(d);
    return s;
}

// The reference colour at plate vertex k (the normal facing the viewer), in 8-bit units.
glm::ivec3 expected_at(const Plate& plate, int k, const Scene& s) {
    SurfacePoint pt;
    pt.position = plate.position[k];
    pt.normal = plate.normal[k];
    pt.to_viewer = s.lighting.viewer == ViewerModel::Local ? glm::normalize(s.camera.eye - pt.position)
                                                           : glm::normalize(s.camera.eye - s.camera.target);
    const glm::dvec3 c = shade(s.draws.at(0).material, s.lighting, pt);
    return {to_unorm8(c.r), to_unorm8(c.g), to_unorm8(c.b)};
}

struct VertexCheck {
    int checked = 0;
    int max_error = 0;
    std::vector<glm::ivec3> expected;  // per checked vertex, in order
};

// Every interior vertex's pixel against the reference, within 1.
VertexCheck check_vertices(const Plate& plate, const Scene& s, const char* what) {
    const RgbaImage img = render_fixed_function(s, kWidth, kHeight);
    VertexCheck r;
    for (int j = 1; j + 1 < kGrid; ++j)
        for (int i = 1; i + 1 < kGrid; ++i) {
            const int k = j * kGrid + i;
            const glm::ivec3 e = expected_at(plate, k, s);
            const uint8_t* p = img.pixel(uint32_t(grid_px(i)), uint32_t(grid_py(j)));
            const glm::ivec3 got(p[0], p[1], p[2]);
            const glm::ivec3 diff = glm::abs(got - e);
            const int err = std::max({diff.r, diff.g, diff.b});
            r.max_error = std::max(r.max_error, err);
            ++r.checked;
            r.expected.push_back(e);
            EXPECT_LE(err, 1) << what << ": vertex (" << i << ", " << j << ") at pixel (" << grid_px(i) << ", "
                              << grid_py(j) << "): GL " << got.r << " " << got.g << " " << got.b << ", reference "
                              << e.r << " " << e.g << " " << e.b;
        }
    std::printf("[gl] %s: %d vertices, max error %d\n", what, r.checked, r.max_error);
    return r;
}

// The largest difference between two sets of expected colours: proves the term under test shows.
int largest_change(const VertexCheck& a, const VertexCheck& b) {
    int worst = 0;
    for (std::size_t k = 0; k < a.expected.size(); ++k) {
        const glm::ivec3 d = glm::abs(a.expected[k] - b.expected[k]);
        worst = std::max({worst, d.r, d.g, d.b});
    }
    return worst;
}

std::vector<glm::ivec3> expected_only(const Plate& plate, const Scene& s) {
    std::vector<glm::ivec3> out;
    for (int j = 1; j + 1 < kGrid; ++j)
        for (int i = 1; i + 1 < kGrid; ++i) out.push_back(expected_at(plate, j * kGrid + i, s));
    return out;
}

int largest_change(const std::vector<glm::ivec3>& a, const std::vector<glm::ivec3>& b) {
    int worst = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        const glm::ivec3 d = glm::abs(a[k] - b[k]);
        worst = std::max({worst, d.r, d.g, d.b});
    }
    return worst;
}

Material plain(const glm::dvec3& ambient, const glm::dvec3& diffuse) {
    Material m;
    m.ambient = ambient;
    m.diffuse = diffuse;
    return m;
}

// A directional light that puts the Blinn-Phong highlight exactly on plate vertex k (h = n there).
glm::dvec3 mirror_direction(const Plate& plate, int k, const Camera& cam) {
    const glm::dvec3 v = glm::normalize(cam.eye - plate.position[k]);
    const glm::dvec3& n = plate.normal[k];
    return 2.0 * glm::dot(n, v) * n - v;
}

constexpr int kCentre = 3 * kGrid + 3;

TEST(GlReference, RendererIsMesa) {
    const std::string name = test::gl_renderer_name();
    std::printf("[gl] GL_RENDERER: %s\n", name.c_str());
    EXPECT_FALSE(name.empty());
}

TEST(GlReference, MatricesAgreeWithLambertsCamera) {
    // Built independently from the camera's fields; lambert's own (Vulkan: y down, depth 0..1)
    // must map every point to the same place.
    Camera cams[2];
    cams[0] = plate_camera();
    cams[1].eye = {-3.0, 2.0, -4.0};
    cams[1].target = {1.0, 0.5, 2.0};
    cams[1].up = {0.2, 1.0, 0.1};
    cams[1].fov_y_degrees = 70.0;
    cams[1].z_near = 0.5;
    cams[1].z_far = 40.0;
    for (const Camera& c : cams) {
        const double aspect = 1.6;
        const glm::dmat4 gl = test::gl_projection_matrix(c, aspect) * test::gl_view_matrix(c);
        const glm::dmat4 vk = projection(c, aspect) * view_rotation(c);
        const glm::dmat4 conventional = projection(c, aspect, DepthMapping::Conventional) * view_rotation(c);
        for (const glm::dvec3 p : {glm::dvec3(0.3, -0.2, 0.5), glm::dvec3(1.0, 1.0, 1.0), glm::dvec3(-0.7, 0.4, 2.5), c.target}) {
            const glm::dvec4 a = gl * glm::dvec4(p, 1.0);
            const glm::dvec4 b = vk * glm::dvec4(p - c.eye, 1.0);
            const glm::dvec4 o = conventional * glm::dvec4(p - c.eye, 1.0);
            EXPECT_NEAR(a.x / a.w, b.x / b.w, 1e-12);
            EXPECT_NEAR(a.y / a.w, -b.y / b.w, 1e-12);  // GL's y points up
            // GL's depth -1..1 against reverse-Z's 1..0 and the conventional 0..1.
            EXPECT_NEAR(1.0 - 0.5 * (a.z / a.w + 1.0), b.z / b.w, 1e-12);
            EXPECT_NEAR(0.5 * (a.z / a.w + 1.0), o.z / o.w, 1e-12);
            EXPECT_EQ(b.x, o.x);  // the mapping changes only z
            EXPECT_EQ(b.y, o.y);
            EXPECT_EQ(b.w, o.w);
        }
    }
}

TEST(GlReference, ImageRowsRunTopToBottom) {
    // A plate covering the upper part only: GL's bottom-up rows must have been flipped.
    Scene s;
    s.camera.eye = {0.0, 0.0, 3.0};
    s.background = {0.0, 0.0, 1.0};
    Mesh quad;
    quad.positions = {{-1, 0.2f, 0}, {1, 0.2f, 0}, {1, 1, 0}, {-1, 1, 0}};
    quad.normals.assign(4, glm::vec3(0, 0, 1));
    quad.indices = {0, 1, 2, 0, 2, 3};
    s.meshes.push_back(quad);
    Draw d;
    d.material = Material::colored({1.0, 0.0, 0.0});
    s.draws.push_back(d);
    s.lighting.ambient = glm::dvec3(1.0);
    const RgbaImage img = render_fixed_function(s, kWidth, kHeight);
    const uint8_t* top = img.pixel(kWidth / 2, 10);  // the quad spans rows 5 to 19
    const uint8_t* bottom = img.pixel(kWidth / 2, kHeight - 10);
    EXPECT_EQ(top[0], 255);
    EXPECT_EQ(top[2], 0);
    EXPECT_EQ(bottom[0], 0);
    EXPECT_EQ(bottom[2], 255);
    EXPECT_EQ(bottom[3], 255);
}

TEST(GlReference, AmbientOnly) {
    const Plate plate = make_plate(plate_camera());
    Lighting l;
    l.ambient = {0.4, 0.3, 0.2};
    const Material m = plain({0.9, 0.6, 0.5}, {0.1, 0.9, 0.2});  // the diffuse colour must not show
    const VertexCheck r = check_vertices(plate, plate_scene(plate, m, l), "scene ambient");
    EXPECT_EQ(r.expected.front(), glm::ivec3(92, 46, 26));
}

TEST(GlReference, PerLightAmbient) {
    const Plate plate = make_plate(plate_camera());
    Lighting l;
    l.ambient = {0.1, 0.1, 0.1};
    Light a = Light::directional({0.0, 0.0, 1.0}, glm::dvec3(0.0));
    a.ambient = {0.3, 0.2, 0.4};
    l.lights.push_back(a);
    Light p;  // a point light's ambient is attenuated
    p.type = LightType::Point;
    p.position = {0.5, 0.5, 1.5};
    p.ambient = {0.4, 0.4, 0.1};
    p.diffuse = p.specular = glm::dvec3(0.0);
    p.attenuation = {1.0, 0.3, 0.0};
    l.lights.push_back(p);
    const Material m = plain({0.9, 0.6, 0.5}, {0.1, 0.9, 0.2});
    const Scene s = plate_scene(plate, m, l);
    check_vertices(plate, s, "per-light ambient");
    Lighting scene_only;
    scene_only.ambient = l.ambient;
    EXPECT_GE(largest_change(expected_only(plate, s), expected_only(plate, plate_scene(plate, m, scene_only))), 40);
}

TEST(GlReference, DiffuseDirectional) {
    const Plate plate = make_plate(plate_camera());
    Lighting l;
    l.ambient = {0.05, 0.05, 0.05};
    l.lights.push_back(Light::directional({-0.3, 0.8, 0.5}, {0.9, 0.8, 0.7}));
    l.lights.push_back(Light::directional({1.0, -0.2, 0.3}, {0.2, 0.3, 0.6}));  // grazing: n.L < 0 at some vertices
    const Material m = plain({0.5, 0.5, 0.5}, {0.8, 0.6, 0.9});
    const Scene s = plate_scene(plate, m, l);
    const VertexCheck r = check_vertices(plate, s, "diffuse, two directional lights");
    Lighting ambient_only;
    ambient_only.ambient = l.ambient;
    EXPECT_GE(largest_change(r.expected, expected_only(plate, plate_scene(plate, m, ambient_only))), 100);
}

TEST(GlReference, SpecularBlinnPhong) {
    const Plate plate = make_plate(plate_camera());
    for (double shininess : {8.0, 32.0, 128.0}) {
        Lighting l;
        l.ambient = glm::dvec3(0.05);
        l.lights.push_back(Light::directional(mirror_direction(plate, kCentre, plate_camera()), {0.6, 0.6, 0.6}));
        l.lights.back().specular = {0.9, 0.8, 0.6};
        Material m = plain({0.3, 0.3, 0.3}, {0.3, 0.2, 0.4});
        m.specular = {0.6, 0.7, 0.5};
        m.shininess = shininess;
        const std::string what = "specular, shininess " + std::to_string(int(shininess));
        const VertexCheck r = check_vertices(plate, plate_scene(plate, m, l), what.c_str());
        Material matte = m;
        matte.specular = glm::dvec3(0.0);
        EXPECT_GE(largest_change(r.expected, expected_only(plate, plate_scene(plate, matte, l))), 100) << what;
    }
}

TEST(GlReference, LocalAndInfiniteViewer) {
    const Plate plate = make_plate(plate_camera());
    Lighting l;
    l.ambient = glm::dvec3(0.05);
    l.lights.push_back(Light::directional(mirror_direction(plate, kCentre, plate_camera()), {0.5, 0.5, 0.5}));
    Material m = plain({0.2, 0.2, 0.2}, {0.2, 0.3, 0.2});
    m.specular = {0.8, 0.8, 0.8};
    m.shininess = 16.0;
    l.viewer = ViewerModel::Local;
    const VertexCheck local = check_vertices(plate, plate_scene(plate, m, l), "local viewer");
    l.viewer = ViewerModel::Infinite;
    const VertexCheck infinite = check_vertices(plate, plate_scene(plate, m, l), "infinite viewer");
    EXPECT_GE(largest_change(local, infinite), 20);
}

TEST(GlReference, Emission) {
    const Plate plate = make_plate(plate_camera());
    Lighting l;
    l.ambient = glm::dvec3(0.1);
    l.lights.push_back(Light::directional({0.2, 0.3, 1.0}, {0.5, 0.5, 0.5}));
    Material m = plain({0.3, 0.3, 0.3}, {0.4, 0.3, 0.2});
    m.emission = {0.3, 0.1, 0.45};
    const VertexCheck r = check_vertices(plate, plate_scene(plate, m, l), "emission");
    Material dark = m;
    dark.emission = glm::dvec3(0.0);
    EXPECT_GE(largest_change(r.expected, expected_only(plate, plate_scene(plate, dark, l))), 100);
}

TEST(GlReference, PointLightAttenuation) {
    const Plate plate = make_plate(plate_camera());
    Lighting l;
    l.ambient = glm::dvec3(0.05);
    Light p;
    p.type = LightType::Point;
    p.position = {-0.8, 1.2, 1.6};
    p.diffuse = {1.0, 0.9, 0.8};
    p.specular = {0.7, 0.7, 0.7};
    p.attenuation = {1.0, 0.1, 0.02};
    l.lights.push_back(p);
    Material m = plain({0.4, 0.4, 0.4}, {0.9, 0.7, 0.8});
    m.specular = {0.3, 0.3, 0.3};
    m.shininess = 10.0;
    const VertexCheck r = check_vertices(plate, plate_scene(plate, m, l), "point light, attenuation 1, 0.1, 0.02");
    l.lights[0].attenuation = {1.0, 0.0, 0.0};
    EXPECT_GE(largest_change(r.expected, expected_only(plate, plate_scene(plate, m, l))), 30);
}

TEST(GlReference, SpotCutoffAndExponent) {
    const Plate plate = make_plate(plate_camera());
    Lighting l;
    l.ambient = glm::dvec3(0.05);
    Light sp;
    sp.type = LightType::Spot;
    sp.position = plate.position[kCentre] + 2.2 * kPlaneNormal + glm::dvec3(0.3, 0.2, 0.0);
    sp.spot_direction = plate.position[kCentre] - sp.position;
    sp.spot_cutoff = 30.0;
    sp.spot_exponent = 10.0;
    sp.diffuse = {1.0, 1.0, 0.9};
    sp.attenuation = {1.0, 0.0, 0.0};
    l.lights.push_back(sp);
    Material m = plain({0.3, 0.3, 0.3}, {0.9, 0.8, 0.7});
    const Scene s = plate_scene(plate, m, l);
    // Both sides of the cone's edge occur among the checked vertices.
    int inside = 0, outside = 0;
    for (int j = 1; j + 1 < kGrid; ++j)
        for (int i = 1; i + 1 < kGrid; ++i) {
            const glm::dvec3 to_p = glm::normalize(plate.position[j * kGrid + i] - sp.position);
            (glm::dot(to_p, glm::normalize(sp.spot_direction)) >= std::cos(30.0 * std::numbers::pi / 180.0) ? inside : outside)++;
        }
    EXPECT_GE(inside, 4);
    EXPECT_GE(outside, 4);
    const VertexCheck r = check_vertices(plate, s, "spot, cutoff 30, exponent 10");
    Lighting point = l;
    point.lights[0].type = LightType::Point;
    EXPECT_GE(largest_change(r.expected, expected_only(plate, plate_scene(plate, m, point))), 50);
}

TEST(GlReference, MirroredModelKeepsItsFront) {
    const Plate plate = make_plate(plate_camera());
    Lighting l;
    l.ambient = glm::dvec3(0.1);
    l.lights.push_back(Light::directional({-0.3, 0.8, 0.5}, {0.8, 0.8, 0.8}));
    const Material m = plain({0.5, 0.4, 0.3}, {0.7, 0.5, 0.3});
    check_vertices(plate, plate_scene(plate, m, l, true), "mirrored model, one-sided");
}

TEST(GlReference, TwoSidedBackFace) {
    const Plate plate = make_plate(plate_camera());
    Lighting l;
    l.ambient = glm::dvec3(0.1);
    l.lights.push_back(Light::directional({-0.3, 0.8, 0.5}, {0.8, 0.8, 0.8}));
    l.lights.push_back(Light::directional({0.2, -0.1, -1.0}, {0.6, 0.2, 0.2}));  // behind: lights the other side
    Material m = plain({0.5, 0.4, 0.3}, {0.7, 0.5, 0.3});
    m.specular = {0.4, 0.4, 0.4};
    m.shininess = 12.0;
    // The back of the surface faces the camera: lit as the side it is (its normal negated).
    check_vertices(plate, plate_scene(plate, m, l, false, Facing::Back, true), "back face, two-sided");
    check_vertices(plate, plate_scene(plate, m, l, true, Facing::Back, true), "back face, two-sided, mirrored");
    // One-sided, the same triangles are culled.
    const RgbaImage culled = render_fixed_function(plate_scene(plate, m, l, false, Facing::Back, false), kWidth, kHeight);
    for (std::size_t i = 0; i < culled.pixels.size(); i += 4) ASSERT_EQ(culled.pixels[i] + culled.pixels[i + 1] + culled.pixels[i + 2], 0);
}

void expect_refused(const Scene& s, const std::string& needle) {
    try {
        render_fixed_function(s, 8, 8);
        ADD_FAILURE() << "accepted; expected a refusal naming '" << needle << "'";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}

TEST(GlReference, RefusesWhatGlCannotExpress) {
    const Plate plate = make_plate(plate_camera());
    Lighting l;
    l.lights.push_back(Light::directional({0.0, 0.0, 1.0}, glm::dvec3(1.0)));
    const Scene good = plate_scene(plate, Material(), l);
    EXPECT_NO_THROW(render_fixed_function(good, 8, 8));

    Scene s = good;
    s.lighting.specular_model = SpecularModel::Phong;
    expect_refused(s, "Phong");
    s = good;
    s.lighting.lights[0].type = LightType::Point;
    s.lighting.lights[0].range = 5.0;
    expect_refused(s, "range");
    s = good;
    s.lighting.lights[0].type = LightType::Spot;
    s.lighting.lights[0].spot_cutoff = 40.0;
    s.lighting.lights[0].spot_inner_cutoff = 30.0;
    expect_refused(s, "smooth cone");
    s = good;
    s.lighting.lights[0].type = LightType::Spot;
    s.lighting.lights[0].spot_cutoff = 40.0;
    s.lighting.lights[0].spot_exponent = 129.0;
    expect_refused(s, "spot exponent");
    s = good;
    s.draws[0].material.shininess = 200.0;
    expect_refused(s, "shininess");
    s = good;
    s.lighting.lights.assign(9, l.lights[0]);
    expect_refused(s, "GL_MAX_LIGHTS");
    s = good;
    s.meshes[0].normals.clear();
    expect_refused(s, "normal");
}

}  // namespace
}  // namespace lambert
