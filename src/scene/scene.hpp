// Scene: what a frame shows, flattened. Builders (the built-in default scene, and later the
// file readers) walk their hierarchy with a ModelStack and emit one Draw per mesh instance, so
// everything downstream sees world-space model matrices in double.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "math/camera.hpp"
#include "math/lighting_model.hpp"
#include "scene/texture.hpp"

namespace lambert {

// Triangle mesh in model space. normals is empty or has one unit normal per position; colors
// is empty or has one linear RGB colour in [0, 1] per position (glTF COLOR_0, alpha dropped),
// which multiplies the ambient and diffuse colours of the draw's material; uvs is empty or has
// one texture coordinate per position (glTF's (0, 0) is the image's top-left corner, u to the
// right, v down), where the draw's base colour texture is read.
struct Mesh {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec3> colors;
    std::vector<glm::vec2> uvs;
    std::vector<uint32_t> indices;  // triangle list, counter-clockwise front faces
};

struct Draw {
    uint32_t mesh = 0;                 // index into Scene::meshes
    glm::dmat4 model{1.0};             // model -> world
    Material material;                 // linear RGB; Material::colored(c) is the lecture's `color`
    bool double_sided = false;         // false: back faces are culled
    int32_t base_texture = -1;         // index into Scene::textures, or -1; read at the mesh's uvs
    // The base colour texture multiplies the diffuse colour, and the ambient colour too unless this
    // is false (an OBJ material whose Ka is its own colour: Ka is drawn untextured, or by its own
    // map_Ka, ambient_texture).
    bool texture_tints_ambient = true;
    // The other maps, each an index into Scene::textures or -1, read at the same uvs (sRGB-encoded
    // like the base colour): the emission texture multiplies material.emission (glTF
    // emissiveTexture, OBJ map_Ke), the specular texture material.specular (OBJ map_Ks), the
    // ambient texture material.ambient where that does not follow the base texture (OBJ map_Ka
    // other than map_Kd; texture_tints_ambient is false then).
    int32_t emission_texture = -1;
    int32_t specular_texture = -1;
    int32_t ambient_texture = -1;
};

// A camera that a model file defines (a glTF camera, placed by the node that uses it), in world
// space: what --camera-index selects (scene/camera_request.hpp).
struct FileCamera {
    std::string name;
    bool orthographic = false;           // lambert renders perspective only: refused when selected
    glm::dvec3 eye{0.0};
    glm::dvec3 forward{0.0, 0.0, -1.0};  // unit: the node's -Z axis
    glm::dvec3 up{0.0, 1.0, 0.0};        // unit: the node's +Y axis
    double fov_y_degrees = 0.0;          // perspective: yfov
    double z_near = 0.0;
    double z_far = std::numeric_limits<double>::infinity();  // glTF's zfar, or none (infinite)
};

// The file cameras one scene keeps: those beyond are left out (a scene file that instances a model
// with cameras many times would otherwise multiply them).
inline constexpr std::size_t kMaxFileCameras = 1024;

struct Scene {
    std::string name;
    std::vector<Mesh> meshes;
    std::vector<Draw> draws;
    Lighting lighting;
    Camera camera;
    // Set when `camera` was fitted to the scene's bounds, looking from this direction (target ->
    // eye): options that turn the view then fit it again (scene/camera_request.hpp).
    std::optional<glm::dvec3> fit_direction;
    std::vector<FileCamera> cameras;  // those of the model files, in the order their nodes are visited
    // lighting.lights holds exactly lambert's default light (scene/default_light.hpp), none of the
    // file's: the camera options turn it with the view.
    bool default_light = false;
    glm::dvec3 background{0.0, 0.0, 0.0};
    std::vector<TextureImage> images;  // each decoded once, however many textures use it
    std::vector<Texture> textures;
    // What the importers could not use but did not refuse (a texture image that is not there, a
    // missing TEXCOORD_n): printed on stderr as "lambert: warning: ..." by the commands.
    std::vector<std::string> warnings;
};

}  // namespace lambert
