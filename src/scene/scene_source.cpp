#include "scene/scene_source.hpp"

#include <filesystem>

#include "math/model_stack.hpp"
#include "scene/bounds.hpp"
#include "scene/default_light.hpp"
#include "scene/default_scene.hpp"
#include "scene/input_error.hpp"
#include "scene/limits.hpp"

namespace lambert {
namespace {

// The fitted camera of a model shown alone looks at its front as glTF defines it (+Z towards the
// viewer) from a little to the right and above (kModelViewDirection, scene/default_light.hpp):
// the front view turned 16.7 degrees to the right (atan 0.3) and raised 18.5 degrees.

Scene model_scene(const std::filesystem::path& path, const SceneFileOptions& options) {
    Scene scene;
    scene.name = path.filename().string();
    scene.lighting.lights.clear();
    ModelStack stack;
    InputFiles files(options.limits.files);
    ImportOptions import = options.import;
    import.max_draws = options.limits.max_draws;
    const InputFile& file = files.open(path, max_model_bytes(path));
    import_model(files, file, path, stack, scene, std::nullopt, import);
    scene.lighting.ambient = glm::dvec3(0.15);
    if (scene.lighting.lights.empty()) {  // for the default view, exactly kDefaultLightDirection
        scene.lighting.lights.push_back(Light::directional(kDefaultLightDirection, glm::dvec3(kDefaultLightIntensity)));
        scene.default_light = true;
    }
    scene.background = {0.05, 0.05, 0.08};
    const auto bounds = world_bounds(scene);
    if (!bounds) throw InputError(path.string() + ": nothing to draw");
    scene.fit_direction = kModelViewDirection;
    scene.camera = fit_camera(*bounds, kModelViewDirection, {0.0, 1.0, 0.0}, 40.0, options.aspect);
    return scene;
}

Scene load_source(const std::string& spec, const SceneFileOptions& options) {
    if (spec == "default") return make_default_scene();
    if (spec == "clear") {
        Scene s = make_default_scene();
        s.draws.clear();
        return s;
    }
    const std::filesystem::path path(spec);
    const std::string ext = model_extension(path);
    if (ext == ".json") return load_scene_file(path, options);
    if (ext == ".gltf" || ext == ".glb" || ext == ".obj") return model_scene(path, options);
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw InputError(quote_input(spec) + ": is a folder; give a scene file (.json) or a model (.gltf, .glb, .obj) in it");
    throw InputError(quote_input(spec) + ": not a built-in scene (default, clear), a scene file (.json) or a model (.gltf, .glb, .obj)");
}

}  // namespace

Scene load_scene(const std::string& spec, const SceneFileOptions& options) {
    Scene scene = load_source(spec, options);
    apply_camera_request(scene, options.camera, options.aspect);
    validate(scene, options.limits, quote_input(spec));
    return scene;
}

}  // namespace lambert
