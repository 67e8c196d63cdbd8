#include "scene/default_scene.hpp"

#include <glm/trigonometric.hpp>

#include "math/model_stack.hpp"
#include "scene/procedural.hpp"

namespace lambert {

Scene make_default_scene() {
    Scene scene;
    scene.name = "default";
    scene.meshes.push_back(make_cube());            // 0
    scene.meshes.push_back(make_sphere(96, 48));    // 1
    const uint32_t cube = 0, sphere = 1;

    ModelStack stack;
    auto draw = [&](uint32_t mesh, glm::dvec3 color) { scene.draws.push_back({mesh, stack.top(), Material::colored(color), false}); };

    stack.translate({0.0, -1.0, 0.0});  // the whole table group
    stack.push();                       // table top: a flattened cube
    stack.scale({3.0, 0.08, 2.0});
    draw(cube, {0.75, 0.75, 0.72});
    stack.pop();

    stack.push();  // an ellipsoid leaning to the left: rotated after a non-uniform scale
    stack.translate({-1.4, 1.0, 0.0});
    stack.rotate(glm::radians(35.0), {0.0, 0.0, 1.0});
    stack.scale({0.45, 0.95, 0.45});
    draw(sphere, {0.85, 0.25, 0.2});
    stack.pop();

    stack.push();  // a turned box with a ball resting on it (child of the box)
    stack.translate({1.2, 0.58, 0.2});
    stack.rotate(glm::radians(30.0), {0.0, 1.0, 0.0});
    stack.push();
    stack.scale({0.5, 0.5, 0.5});
    draw(cube, {0.25, 0.4, 0.85});
    stack.pop();
    stack.translate({0.0, 0.85, 0.0});
    stack.scale({0.35, 0.35, 0.35});
    draw(sphere, {0.9, 0.75, 0.2});
    stack.pop();

    stack.push();  // a flat disc-like ellipsoid tilted towards the camera
    stack.translate({0.0, 0.45, 0.9});
    stack.rotate(glm::radians(-50.0), {1.0, 0.0, 0.0});
    stack.scale({0.6, 0.6, 0.15});
    draw(sphere, {0.3, 0.75, 0.35});
    stack.pop();

    scene.lighting.ambient = {0.15, 0.15, 0.15};
    scene.lighting.lights.push_back(Light::directional(glm::dvec3(-0.5, 0.8, 0.6), glm::dvec3(0.85, 0.85, 0.85)));
    scene.camera.eye = {0.0, 1.6, 5.5};
    scene.camera.target = {0.0, -0.3, 0.0};
    scene.camera.fov_y_degrees = 40.0;
    scene.background = {0.05, 0.05, 0.08};
    return scene;
}

}  // namespace lambert
