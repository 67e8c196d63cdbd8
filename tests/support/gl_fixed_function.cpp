#include "support/gl_fixed_function.hpp"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace lambert::test {

namespace {

// GL 1.x has no upper limit of its own for these in lambert's Material/Light; the spec's.
constexpr double kMaxGlExponent = 128.0;

[[noreturn]] void cannot(const std::string& what) {
    throw std::invalid_argument("OpenGL fixed-function lighting cannot express " + what);
}

std::string light_name(std::size_t i) { return "lights[" + std::to_string(i) + "]"; }

void check_expressible(const Scene& scene) {
    const Lighting& lighting = scene.lighting;
    if (lighting.specular_model != SpecularModel::BlinnPhong)
        cannot("the Phong specular model (r.v): GL has Blinn-Phong (n.h) only");
    for (std::size_t i = 0; i < lighting.lights.size(); ++i) {
        const Light& l = lighting.lights[i];
        if (std::isfinite(l.range)) cannot(light_name(i) + ": a finite range (glTF's window)");
        if (l.type == LightType::Spot) {
            if (l.spot_inner_cutoff < l.spot_cutoff) cannot(light_name(i) + ": a smooth cone edge (spot_inner_cutoff)");
            if (!(l.spot_exponent >= 0.0 && l.spot_exponent <= kMaxGlExponent))
                cannot(light_name(i) + ": a spot exponent outside [0, 128]");
            if (!((l.spot_cutoff >= 0.0 && l.spot_cutoff <= 90.0) || l.spot_cutoff == 180.0))
                cannot(light_name(i) + ": a spot cutoff outside [0, 90] and not 180");
        }
        if (l.type != LightType::Directional &&
            !(l.attenuation.x >= 0.0 && l.attenuation.y >= 0.0 && l.attenuation.z >= 0.0))
            cannot(light_name(i) + ": a negative attenuation factor");
    }
    for (std::size_t d = 0; d < scene.draws.size(); ++d) {
        const Draw& draw = scene.draws[d];
        if (draw.mesh >= scene.meshes.size()) throw std::invalid_argument("draws[" + std::to_string(d) + "]: no such mesh");
        if (!(draw.material.shininess >= 0.0 && draw.material.shininess <= kMaxGlExponent))
            cannot("draws[" + std::to_string(d) + "]: a shininess outside [0, 128]");
    }
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        if (mesh.normals.size() != mesh.positions.size())
            cannot("meshes[" + std::to_string(m) + "] (" + mesh.name + "): a mesh without one normal per position");
        if (mesh.indices.size() % 3 != 0) throw std::invalid_argument("meshes[" + std::to_string(m) + "]: not a triangle list");
        for (uint32_t index : mesh.indices)
            if (index >= mesh.positions.size())
                throw std::invalid_argument("meshes[" + std::to_string(m) + "]: an index past the positions");
    }
}

class OsMesaContext {
public:
    OsMesaContext(uint32_t width, uint32_t height) : buffer_(std::size_t(width) * height * 4) {
        // RGBA, 24-bit depth, no stencil, no accumulation buffer.
        ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
        if (!ctx_) throw std::runtime_error("OSMesaCreateContextExt failed");
        if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, GLsizei(width), GLsizei(height))) {
            OSMesaDestroyContext(ctx_);
            throw std::runtime_error("OSMesaMakeCurrent failed");
        }
    }
    ~OsMesaContext() {
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);  // unbind: never destroy the current context
        OSMesaDestroyContext(ctx_);
    }
    OsMesaContext(const OsMesaContext&) = delete;
    OsMesaContext& operator=(const OsMesaContext&) = delete;

    // Rows bottom to top, as GL stores them (OSMESA_Y_UP is the default).
    const std::vector<uint8_t>& pixels() const { return buffer_; }

private:
    OSMesaContext ctx_ = nullptr;
    std::vector<uint8_t> buffer_;
};

void check_gl(const char* where) {
    const GLenum e = glGetError();
    if (e != GL_NO_ERROR) throw std::runtime_error(std::string("GL error ") + std::to_string(e) + " at " + where);
}

void load(GLenum mode, const glm::dmat4& m) {
    glMatrixMode(mode);
    glLoadMatrixd(&m[0][0]);  // column-major, as glm stores it
}

void rgba(GLenum light_or_face, GLenum pname, const glm::dvec3& c, bool is_light) {
    const GLfloat v[4] = {float(c.r), float(c.g), float(c.b), 1.0f};
    if (is_light)
        glLightfv(light_or_face, pname, v);
    else
        glMaterialfv(light_or_face, pname, v);
}

void set_light(GLenum id, const Light& l) {
    glEnable(id);
    rgba(id, GL_AMBIENT, l.ambient, true);
    rgba(id, GL_DIFFUSE, l.diffuse, true);
    rgba(id, GL_SPECULAR, l.specular, true);
    // Specified while the modelview is the view matrix: GL stores them in eye space.
    if (l.type == LightType::Directional) {
        const glm::dvec3 d = glm::normalize(l.direction);  // towards the light
        const GLfloat pos[4] = {float(d.x), float(d.y), float(d.z), 0.0f};
        glLightfv(id, GL_POSITION, pos);
        glLightf(id, GL_SPOT_CUTOFF, 180.0f);
        return;
    }
    const GLfloat pos[4] = {float(l.position.x), float(l.position.y), float(l.position.z), 1.0f};
    glLightfv(id, GL_POSITION, pos);
    glLightf(id, GL_CONSTANT_ATTENUATION, float(l.attenuation.x));
    glLightf(id, GL_LINEAR_ATTENUATION, float(l.attenuation.y));
    glLightf(id, GL_QUADRATIC_ATTENUATION, float(l.attenuation.z));
    if (l.type == LightType::Spot) {
        const glm::dvec3 s = glm::normalize(l.spot_direction);
        const GLfloat dir[3] = {float(s.x), float(s.y), float(s.z)};
        glLightfv(id, GL_SPOT_DIRECTION, dir);
        glLightf(id, GL_SPOT_CUTOFF, float(l.spot_cutoff));
        glLightf(id, GL_SPOT_EXPONENT, float(l.spot_exponent));
    } else {
        glLightf(id, GL_SPOT_CUTOFF, 180.0f);
    }
}

void set_material(const Material& m) {
    rgba(GL_FRONT_AND_BACK, GL_AMBIENT, m.ambient, false);
    rgba(GL_FRONT_AND_BACK, GL_DIFFUSE, m.diffuse, false);
    rgba(GL_FRONT_AND_BACK, GL_SPECULAR, m.specular, false);
    rgba(GL_FRONT_AND_BACK, GL_EMISSION, m.emission, false);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, float(m.shininess));
}

}  // namespace

glm::dmat4 gl_view_matrix(const Camera& c) {
    // gluLookAt: rows s, u, -f, then the eye moved to the origin.
    const glm::dvec3 f = glm::normalize(c.target - c.eye);
    const glm::dvec3 s = glm::normalize(glm::cross(f, c.up));
    const glm::dvec3 u = glm::cross(s, f);
    glm::dmat4 m(1.0);  // m[column][row]
    for (int i = 0; i < 3; ++i) {
        m[i][0] = s[i];
        m[i][1] = u[i];
        m[i][2] = -f[i];
    }
    m[3][0] = -glm::dot(s, c.eye);
    m[3][1] = -glm::dot(u, c.eye);
    m[3][2] = glm::dot(f, c.eye);
    return m;
}

glm::dmat4 gl_projection_matrix(const Camera& c, double aspect) {
    // gluPerspective.
    const double f = 1.0 / std::tan(c.fov_y_degrees * std::numbers::pi / 360.0);
    const double n = c.z_near, fa = c.z_far;
    glm::dmat4 m(0.0);
    m[0][0] = f / aspect;
    m[1][1] = f;
    m[2][3] = -1.0;
    if (std::isinf(fa)) {  // the limit of gluPerspective for an infinite far plane
        m[2][2] = -1.0;
        m[3][2] = -2.0 * n;
        return m;
    }
    m[2][2] = (fa + n) / (n - fa);
    m[3][2] = 2.0 * fa * n / (n - fa);
    return m;
}

std::string gl_renderer_name() {
    OsMesaContext ctx(1, 1);
    const GLubyte* name = glGetString(GL_RENDERER);
    return name ? std::string(reinterpret_cast<const char*>(name)) : std::string("?");
}

RgbaImage render_fixed_function(const Scene& scene, uint32_t width, uint32_t height) {
    if (width == 0 || height == 0) throw std::invalid_argument("render_fixed_function: empty image");
    check_expressible(scene);
    OsMesaContext ctx(width, height);

    GLint max_lights = 0;
    glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
    if (scene.lighting.lights.size() > std::size_t(max_lights))
        cannot(std::to_string(scene.lighting.lights.size()) + " lights: GL_MAX_LIGHTS is " + std::to_string(max_lights));

    glViewport(0, 0, GLsizei(width), GLsizei(height));
    glDisable(GL_DITHER);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(float(scene.background.r), float(scene.background.g), float(scene.background.b), 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const glm::dmat4 view = gl_view_matrix(scene.camera);
    load(GL_PROJECTION, gl_projection_matrix(scene.camera, double(width) / double(height)));
    load(GL_MODELVIEW, view);

    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);  // normals go through the inverse transpose of the modelview; non-uniform scale
    const Lighting& lighting = scene.lighting;
    const GLfloat ambient[4] = {float(lighting.ambient.r), float(lighting.ambient.g), float(lighting.ambient.b), 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, lighting.viewer == ViewerModel::Local ? GL_TRUE : GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);  // specular summed before the clamp
    for (std::size_t i = 0; i < lighting.lights.size(); ++i) set_light(GLenum(GL_LIGHT0 + i), lighting.lights[i]);
    check_gl("lights");

    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
    for (const Draw& d : scene.draws) {
        const Mesh& mesh = scene.meshes[d.mesh];
        if (mesh.indices.empty()) continue;
        set_material(d.material);
        // A mirrored model matrix reverses the winding on screen: its outside stays the front.
        const bool mirrored = glm::determinant(glm::dmat3(d.model)) < 0.0;
        glFrontFace(mirrored ? GL_CW : GL_CCW);
        if (d.double_sided) {
            glDisable(GL_CULL_FACE);
            glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        } else {
            glEnable(GL_CULL_FACE);
            glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
        }
        load(GL_MODELVIEW, view * d.model);
        glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
        glNormalPointer(GL_FLOAT, 0, mesh.normals.data());
        glDrawElements(GL_TRIANGLES, GLsizei(mesh.indices.size()), GL_UNSIGNED_INT, mesh.indices.data());
        check_gl("draw");
    }
    glFinish();
    check_gl("finish");

    // GL's rows run bottom to top; lambert's images top to bottom.
    RgbaImage image;
    image.width = width;
    image.height = height;
    image.pixels.resize(std::size_t(width) * height * 4);
    const std::size_t row = std::size_t(width) * 4;
    for (uint32_t y = 0; y < height; ++y)
        std::memcpy(image.pixels.data() + y * row, ctx.pixels().data() + (height - 1 - y) * row, row);
    for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
    return image;
}

}  // namespace lambert::test
