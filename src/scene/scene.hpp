// Scene: what a frame shows, flattened. Builders (the built-in default scene, and later the
// file readers) walk their hierarchy with a ModelStack and emit one Draw per mesh instance, so
// everything downstream sees world-space model matrices in double.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "math/camera.hpp"
#include "math/lighting_model.hpp"

namespace lambert {

// Triangle mesh in model space. normals is empty or has one unit normal per position.
struct Mesh {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<uint32_t> indices;  // triangle list, counter-clockwise front faces
};

struct Draw {
    uint32_t mesh = 0;                 // index into Scene::meshes
    glm::dmat4 model{1.0};             // model -> world
    Material material;                 // linear RGB; Material::colored(c) is the lecture's `color`
    bool double_sided = false;         // false: back faces are culled
};

struct Scene {
    std::string name;
    std::vector<Mesh> meshes;
    std::vector<Draw> draws;
    Lighting lighting;
    Camera camera;
    glm::dvec3 background{0.0, 0.0, 0.0};
};

}  // namespace lambert
