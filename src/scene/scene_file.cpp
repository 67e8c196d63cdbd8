#include "scene/scene_file.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <tuple>
#include <set>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>

#include "math/model_stack.hpp"
#include "scene/bounds.hpp"
#include "scene/default_light.hpp"
#include "scene/input_files.hpp"
#include "scene/json_reader.hpp"
#include "scene/limits.hpp"
#include "scene/procedural.hpp"

namespace lambert {
namespace {

constexpr std::uintmax_t kMaxSceneBytes = 64u << 20;
constexpr std::size_t kMaxDepth = 256;          // nesting of nodes and groups
constexpr uint32_t kMaxSegments = 4096;
// Limits on what a small file can make the loader build, each checked before the work is done:
// groups instanced inside groups multiply (20 levels of two uses each are a million nodes), and
// a few bytes of "segments" ask for millions of vertices.
constexpr std::size_t kMaxNodeVisits = std::size_t{1} << 16;   // nodes walked, each group use counted
constexpr uint64_t kMaxProceduralVertices = uint64_t{1} << 22; // summed over distinct procedural meshes
constexpr double kDefaultGrey = 0.8;

struct CachedModel {
    Scene fragment;                  // the file imported under an identity stack
    std::optional<uint32_t> base;    // index of its first mesh in the scene, once appended
};

// A direction given in the file: finite, not zero (normalized where it is used).
glm::dvec3 direction_of(const JsonReader& v) {
    const glm::dvec3 d = v.vec3();
    const double len = glm::length(d);
    if (!(len > 0.0)) v.fail("must not be the zero vector");
    if (!std::isfinite(len)) v.fail("its length must be finite (it overflows)");
    return d;
}

// A number >= 0 (finite), with the same words for every key that has no upper bound.
double non_negative(const JsonReader& v) {
    const double x = v.number();
    if (!(x >= 0.0)) v.fail("must be >= 0, got " + v.value().dump());
    return x;
}

const char* type_name(LightType t) {
    switch (t) {
        case LightType::Directional: return "directional";
        case LightType::Point: return "point";
        default: return "spot";
    }
}

// One light of "lights" (docs/scene-format.md#lights). Keys of another type are refused by name.
Light read_light(const JsonReader& l) {
    l.allow_keys({"type", "direction", "position", "ambient", "diffuse", "specular", "attenuation", "range",
                  "spot_direction", "spot_cutoff", "spot_exponent", "spot_inner_cutoff"});
    Light light;
    if (l.has("type")) {
        const JsonReader t = l.at("type");
        const std::string name = t.string();
        if (name == "directional") light.type = LightType::Directional;
        else if (name == "point") light.type = LightType::Point;
        else if (name == "spot") light.type = LightType::Spot;
        else t.fail("unknown light type \"" + name + "\" (allowed: directional, point, spot)");
    }
    const bool positional = light.type != LightType::Directional;
    const bool spot = light.type == LightType::Spot;
    struct Applies {
        const char* key;
        bool applies;
        const char* used_by;
    };
    const Applies keys[] = {{"direction", !positional, "directional lights"},
                            {"position", positional, "point and spot lights"},
                            {"attenuation", positional, "point and spot lights"},
                            {"range", positional, "point and spot lights"},
                            {"spot_direction", spot, "spot lights"},
                            {"spot_cutoff", spot, "spot lights"},
                            {"spot_exponent", spot, "spot lights"},
                            {"spot_inner_cutoff", spot, "spot lights"}};
    for (const Applies& k : keys)
        if (!k.applies && l.has(k.key))
            l.at(k.key).fail(std::string("does not apply to a ") + type_name(light.type) + " light (only " + k.used_by +
                             " have it)");

    if (positional) {
        light.position = l.at("position").vec3();
    } else {
        light.direction = direction_of(l.at("direction"));
    }
    light.ambient = l.has("ambient") ? l.at("ambient").vec3_in(0.0, 1e6) : glm::dvec3(0.0);
    light.diffuse = l.has("diffuse") ? l.at("diffuse").vec3_in(0.0, 1e6) : glm::dvec3(1.0);
    light.specular = l.has("specular") ? l.at("specular").vec3_in(0.0, 1e6) : light.diffuse;
    if (l.has("attenuation")) {
        const JsonReader a = l.at("attenuation");
        a.vec3();  // the shape, with its own message
        for (int c = 0; c < 3; ++c) light.attenuation[c] = non_negative(a.element(std::size_t(c)));
        if (light.attenuation == glm::dvec3(0.0))
            a.fail("must not be all zero (k0 + k1 d + k2 d^2 would be 0: infinitely bright)");
    }
    if (l.has("range")) {
        const JsonReader r = l.at("range");
        light.range = r.number();
        if (!(light.range > 0.0)) r.fail("must be > 0, got " + r.value().dump());
    }
    if (spot) {
        light.spot_direction = direction_of(l.at("spot_direction"));
        if (l.has("spot_cutoff")) {
            const JsonReader c = l.at("spot_cutoff");
            light.spot_cutoff = c.number();
            if (!((light.spot_cutoff >= 0.0 && light.spot_cutoff <= 90.0) || light.spot_cutoff == 180.0))
                c.fail("must be in [0, 90] (degrees) or exactly 180 (no cone), got " + c.value().dump());
        }
        if (l.has("spot_exponent")) light.spot_exponent = non_negative(l.at("spot_exponent"));
        if (l.has("spot_inner_cutoff")) {
            const JsonReader c = l.at("spot_inner_cutoff");
            light.spot_inner_cutoff = c.number();
            if (!(light.spot_inner_cutoff >= 0.0 && light.spot_inner_cutoff < light.spot_cutoff))
                c.fail("must be in [0, spot_cutoff) = [0, " + nlohmann::json(light.spot_cutoff).dump() +
                       ") (degrees), got " + c.value().dump());
        }
    }
    return light;
}

// A material, named in "materials" or inline as a node's "material" (docs/scene-format.md#materials).
// "color" sets ambient and diffuse; an explicit "ambient" or "diffuse" wins over it.
Material read_material(const JsonReader& m) {
    m.allow_keys({"color", "ambient", "diffuse", "specular", "emission", "shininess"});
    Material mat;
    if (m.has("color")) mat = Material::colored(m.at("color").vec3_in(0.0, 1.0));
    if (m.has("ambient")) mat.ambient = m.at("ambient").vec3_in(0.0, 1.0);
    if (m.has("diffuse")) mat.diffuse = m.at("diffuse").vec3_in(0.0, 1.0);
    if (m.has("specular")) mat.specular = m.at("specular").vec3_in(0.0, 1.0);
    if (m.has("emission")) mat.emission = m.at("emission").vec3_in(0.0, 1e6);
    if (m.has("shininess")) mat.shininess = non_negative(m.at("shininess"));
    return mat;
}

class Loader {
public:
    Loader(const std::filesystem::path& path, const SceneFileOptions& options)
        : path_(path), file_(path.string()), options_(options), files_(options.limits.files) {}

    Scene load();

private:
    void read_camera(const JsonReader& j, bool& fit, glm::dvec3& fit_direction);
    void read_lights(const JsonReader& j);
    void read_materials(const JsonReader& j);
    void walk(const JsonReader& node, std::optional<Material> inherited);
    void apply_transform(const JsonReader& op);
    void draw_mesh(const JsonReader& mesh, const JsonReader& node, const std::optional<Material>& material, bool double_sided);
    uint32_t procedural(const JsonReader& mesh, const std::string& type);
    void instance_file(const JsonReader& mesh, const std::optional<Material>& material);

    std::filesystem::path path_;
    std::string file_;
    SceneFileOptions options_;
    InputFiles files_;                    // the scene file and every file it names: one budget
    const InputFile* scene_file_ = nullptr;
    const nlohmann::json* groups_ = nullptr;
    Scene scene_;
    ModelStack stack_;
    std::map<std::string, Material> materials_;
    std::map<std::string, uint32_t> procedural_cache_;
    // (file id, flat normals, smooth angle or -1): one import per distinct file and normal rule
    using CacheKey = std::tuple<std::pair<uint64_t, uint64_t>, bool, double>;
    std::map<CacheKey, CachedModel> file_cache_;
    std::set<std::string> active_groups_;
    std::size_t depth_ = 0;
    std::size_t nodes_visited_ = 0;
    uint64_t procedural_vertices_ = 0;
    bool explicit_near_ = false;  // the camera gave "near" (and maybe "far")
};

Scene Loader::load() {
    scene_file_ = &files_.open(path_, kMaxSceneBytes);
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(*scene_file_->bytes);
    } catch (const nlohmann::json::exception& e) {  // syntax (with line and column) or number overflow
        throw InputError(file_ + ": not valid JSON: " + quote_input(e.what()));
    }
    const JsonReader root(doc, file_);
    root.allow_keys({"lambert", "name", "camera", "ambient", "background", "lights", "materials", "groups", "nodes",
                     "specular_model", "viewer"});
    if (root.has("lambert")) {  // the format version; files without it are version 1
        const JsonReader version = root.at("lambert");
        const uint32_t v = version.integer_in(1, std::numeric_limits<uint32_t>::max());
        if (v != 1)
            version.fail("format version " + std::to_string(v) + " is newer than this lambert reads (version 1); "
                         "it was written for a later lambert");
    }
    scene_.name = root.has("name") ? root.at("name").string() : path_.stem().string();
    scene_.lighting.ambient = root.has("ambient") ? root.at("ambient").vec3_in(0.0, 1e6) : glm::dvec3(0.1);
    scene_.background = root.has("background") ? root.at("background").vec3_in(0.0, 1.0) : glm::dvec3(0.0);
    scene_.lighting.lights.clear();
    if (root.has("specular_model")) {
        const JsonReader m = root.at("specular_model");
        const std::string v = m.string();
        if (v == "blinn-phong") scene_.lighting.specular_model = SpecularModel::BlinnPhong;
        else if (v == "phong") scene_.lighting.specular_model = SpecularModel::Phong;
        else m.fail("must be \"blinn-phong\" or \"phong\", got \"" + v + "\"");
    }
    if (root.has("viewer")) {
        const JsonReader m = root.at("viewer");
        const std::string v = m.string();
        if (v == "local") scene_.lighting.viewer = ViewerModel::Local;
        else if (v == "infinite") scene_.lighting.viewer = ViewerModel::Infinite;
        else m.fail("must be \"local\" or \"infinite\", got \"" + v + "\"");
    }
    if (root.has("lights")) read_lights(root.at("lights"));
    if (root.has("materials")) read_materials(root.at("materials"));
    if (root.has("groups")) {
        root.at("groups").require_object();
        groups_ = &root.at("groups").value();
    }

    const JsonReader nodes = root.at("nodes");
    for (std::size_t i = 0; i < nodes.array_size(); ++i) walk(nodes.element(i), std::nullopt);
    if (scene_.draws.empty()) root.fail("the scene draws nothing (no node has a mesh)");

    bool fit = true;
    glm::dvec3 fit_direction(0.0, 0.35, 1.0);
    if (root.has("camera")) read_camera(root.at("camera"), fit, fit_direction);
    const std::optional<Bounds> bounds = world_bounds(scene_);
    if (!bounds) root.fail("the scene draws nothing");
    if (fit) {
        scene_.camera = fit_camera(*bounds, fit_direction, scene_.camera.up, scene_.camera.fov_y_degrees, options_.aspect);
        scene_.fit_direction = fit_direction;
    } else if (!explicit_near_) {
        // The near plane as far out as the scene's bounds allow, seen from the eye; no far plane.
        scene_.camera.z_far = std::numeric_limits<double>::infinity();
        scene_.camera.z_near = near_plane_for(*bounds, scene_.camera.eye, scene_.camera.target - scene_.camera.eye);
    }
    // No "lights" key and no light from a model file: the default light of a bare model, placed
    // for this camera ("lights": [] asks for none).
    if (!root.has("lights") && scene_.lighting.lights.empty()) {
        scene_.lighting.lights.push_back(default_light_for(scene_.camera));
        scene_.default_light = true;
    }
    return std::move(scene_);
}

void Loader::read_camera(const JsonReader& j, bool& fit, glm::dvec3& fit_direction) {
    if (j.is_string()) {
        if (j.string() != "fit") j.fail("must be \"fit\" or an object");
        return;
    }
    j.allow_keys({"fit", "direction", "eye", "target", "up", "fov_y", "near", "far"});
    Camera& cam = scene_.camera;
    cam.up = j.vec3_or("up", cam.up);
    if (glm::length(cam.up) == 0.0) j.at("up").fail("must not be the zero vector");
    if (j.has("fov_y")) cam.fov_y_degrees = j.at("fov_y").number_in(1.0, 170.0);
    fit = j.has("fit") ? j.at("fit").boolean() : !j.has("eye");
    if (fit) {
        for (const char* k : {"eye", "target", "near", "far"})
            if (j.has(k)) j.at(k).fail("not used with \"fit\": true");
        if (j.has("direction")) {
            fit_direction = j.at("direction").vec3();
            if (glm::length(fit_direction) == 0.0) j.at("direction").fail("must not be the zero vector");
        }
        return;
    }
    if (j.has("direction")) j.at("direction").fail("only used with \"fit\": true");
    cam.eye = j.at("eye").vec3();
    cam.target = j.at("target").vec3();
    if (glm::length(cam.target - cam.eye) == 0.0) j.at("target").fail("must differ from eye");
    if (glm::length(glm::cross(cam.target - cam.eye, cam.up)) == 0.0) j.at("up").fail("must not be parallel to the view direction");
    if (j.has("far") && !j.has("near")) j.fail("\"far\" needs \"near\"");
    if (j.has("near")) {
        cam.z_near = j.at("near").number_in(1e-300, 1e300);
        cam.z_far = std::numeric_limits<double>::infinity();  // no "far": an infinite far plane
        if (j.has("far")) {
            cam.z_far = j.at("far").number_in(1e-300, 1e300);
            if (!(cam.z_far > cam.z_near)) j.at("far").fail("must be greater than near");
        }
        explicit_near_ = true;
    }
}

void Loader::read_lights(const JsonReader& j) {
    const std::size_t n = j.array_size();
    if (n > kMaxLights)  // before any is read (the same words as validate())
        j.fail("the scene has " + std::to_string(n) + " lights; at most " + std::to_string(kMaxLights) + " are supported");
    for (std::size_t i = 0; i < n; ++i) scene_.lighting.lights.push_back(read_light(j.element(i)));
}

void Loader::read_materials(const JsonReader& j) {
    j.require_object();
    for (const auto& item : j.value().items()) materials_[item.key()] = read_material(j.at(item.key()));
}

void Loader::walk(const JsonReader& node, std::optional<Material> inherited) {
    node.allow_keys({"name", "transform", "mesh", "material", "color", "double_sided", "children", "group"});
    if (++depth_ > kMaxDepth) node.fail("nodes nested deeper than " + std::to_string(kMaxDepth));
    if (++nodes_visited_ > kMaxNodeVisits)
        node.fail("the scene expands to more than " + std::to_string(kMaxNodeVisits) +
                  " nodes (each use of a group counts its nodes again)");
    if (node.has("name")) node.at("name").string();

    std::optional<Material> material = std::move(inherited);
    if (node.has("material")) {
        const JsonReader m = node.at("material");
        if (m.is_object()) {
            material = read_material(m);
        } else {
            const std::string name = m.string();
            const auto it = materials_.find(name);
            if (it == materials_.end()) m.fail("no material named \"" + name + "\"");
            material = it->second;
        }
    }
    // The shorthand {"material": {"color": c}}; on the same node it wins over "material".
    if (node.has("color")) material = Material::colored(node.at("color").vec3_in(0.0, 1.0));
    const bool double_sided = node.has("double_sided") && node.at("double_sided").boolean();

    stack_.push();
    if (node.has("transform")) {
        const JsonReader ops = node.at("transform");
        for (std::size_t i = 0; i < ops.array_size(); ++i) apply_transform(ops.element(i));
    }
    if (node.has("mesh")) draw_mesh(node.at("mesh"), node, material, double_sided);
    if (node.has("group")) {
        const JsonReader g = node.at("group");
        const std::string name = g.string();
        if (!groups_ || !groups_->contains(name)) g.fail("no group named \"" + name + "\"");
        if (!active_groups_.insert(name).second) g.fail("group \"" + name + "\" contains itself (a cycle)");
        const JsonReader members(groups_->at(name), file_, "groups." + name);
        for (std::size_t i = 0; i < members.array_size(); ++i) walk(members.element(i), material);
        active_groups_.erase(name);
    }
    if (node.has("children")) {
        const JsonReader children = node.at("children");
        for (std::size_t i = 0; i < children.array_size(); ++i) walk(children.element(i), material);
    }
    stack_.pop();
    --depth_;
}

void Loader::apply_transform(const JsonReader& op) {
    op.require_object();
    if (op.value().size() != 1) op.fail("must have exactly one of translate, rotate, scale, matrix");
    if (op.has("translate")) {
        stack_.translate(op.at("translate").vec3());
    } else if (op.has("rotate")) {
        const JsonReader r = op.at("rotate");
        r.allow_keys({"angle", "axis"});
        const glm::dvec3 axis = r.at("axis").vec3();
        if (!(glm::length(axis) > 0.0)) r.at("axis").fail("must not be the zero vector");
        stack_.rotate(glm::radians(r.at("angle").number()), axis);
    } else if (op.has("scale")) {
        const JsonReader s = op.at("scale");
        stack_.scale(s.value().is_number() ? glm::dvec3(s.number()) : s.vec3());
    } else if (op.has("matrix")) {
        const JsonReader m = op.at("matrix");
        if (m.array_size() != 16) m.fail("must be an array of 16 numbers (column-major)");
        glm::dmat4 mat;
        for (int i = 0; i < 16; ++i) glm::value_ptr(mat)[i] = m.element(std::size_t(i)).number();
        if (mat[0][3] != 0.0 || mat[1][3] != 0.0 || mat[2][3] != 0.0 || mat[3][3] != 1.0)
            m.fail("must be affine: its last row must be 0 0 0 1 (entries 3, 7, 11, 15)");
        stack_.multiply(mat);
    } else {
        op.fail("unknown transform \"" + op.value().begin().key() + "\" (allowed: translate, rotate, scale, matrix)");
    }
    const glm::dmat4& top = stack_.top();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(top[c][r])) op.fail("the composed transform overflows to a non-finite value");
}

void Loader::draw_mesh(const JsonReader& mesh, const JsonReader& node, const std::optional<Material>& material,
                       bool double_sided) {
    if (mesh.has("file")) {
        if (node.has("double_sided")) node.at("double_sided").fail("not used with a file mesh (the file decides)");
        instance_file(mesh, material);
        return;
    }
    const std::string type = mesh.is_string() ? mesh.string() : mesh.at("type").string();
    const uint32_t index = procedural(mesh, type);
    const std::size_t max_draws = options_.limits.max_draws;
    if (scene_.draws.size() + 1 > max_draws) mesh.fail("the scene has more than " + std::to_string(max_draws) + " draws");
    scene_.draws.push_back({index, stack_.top(), material.value_or(Material::colored(glm::dvec3(kDefaultGrey))), double_sided});
}

uint32_t Loader::procedural(const JsonReader& mesh, const std::string& type) {
    const bool object = mesh.is_object();
    auto count = [&](const char* key, uint32_t fallback, uint32_t lo) {
        return object && mesh.has(key) ? mesh.at(key).integer_in(lo, kMaxSegments) : fallback;
    };
    // Counts the vertices of a mesh about to be generated (an upper bound) against the budget.
    auto budget = [&](uint64_t vertices) {
        procedural_vertices_ += vertices;
        if (procedural_vertices_ > kMaxProceduralVertices)
            mesh.fail("the scene's procedural meshes would have " + std::to_string(procedural_vertices_) +
                      " vertices; at most " + std::to_string(kMaxProceduralVertices) +
                      " are allowed (use fewer segments or rings)");
    };
    auto grid = [](uint32_t a, uint32_t b) { return (uint64_t{a} + 1) * (uint64_t{b} + 1); };
    std::string key;
    Mesh m;
    if (type == "sphere") {
        if (object) mesh.allow_keys({"type", "segments", "rings"});
        const uint32_t seg = count("segments", 64, 3), rings = count("rings", 32, 2);
        key = "sphere:" + std::to_string(seg) + ":" + std::to_string(rings);
        if (!procedural_cache_.count(key)) {
            budget(grid(seg, rings));
            m = make_sphere(seg, rings);
        }
    } else if (type == "cube" || type == "plane") {
        if (object) mesh.allow_keys({"type"});
        key = type;
        if (!procedural_cache_.count(key)) m = type == "cube" ? make_cube() : make_plane();
    } else if (type == "cylinder") {
        if (object) mesh.allow_keys({"type", "segments"});
        const uint32_t seg = count("segments", 64, 3);
        key = "cylinder:" + std::to_string(seg);
        if (!procedural_cache_.count(key)) {
            budget(4 * (uint64_t{seg} + 2));
            m = make_cylinder(seg);
        }
    } else if (type == "torus") {
        if (object) mesh.allow_keys({"type", "segments", "rings", "major", "minor"});
        const uint32_t seg = count("segments", 64, 3), rings = count("rings", 32, 3);
        const double major = object && mesh.has("major") ? mesh.at("major").number_in(1e-30, 1e30) : 1.0;
        const double minor = object && mesh.has("minor") ? mesh.at("minor").number_in(1e-30, 1e30) : 0.3;
        if (!(minor < major)) mesh.fail("torus needs minor < major");
        key = "torus:" + std::to_string(seg) + ":" + std::to_string(rings) + ":" + std::to_string(major) + ":" +
              std::to_string(minor);
        if (!procedural_cache_.count(key)) {
            budget(grid(seg, rings));
            m = make_torus(major, minor, seg, rings);
        }
    } else {
        (object ? mesh.at("type") : mesh).fail("unknown mesh type \"" + type +
                                               "\" (allowed: sphere, cube, plane, cylinder, torus, or {\"file\": ...})");
    }
    const auto it = procedural_cache_.find(key);
    if (it != procedural_cache_.end()) return it->second;
    scene_.meshes.push_back(std::move(m));
    const auto index = static_cast<uint32_t>(scene_.meshes.size() - 1);
    procedural_cache_[key] = index;
    return index;
}

void Loader::instance_file(const JsonReader& mesh, const std::optional<Material>& material) {
    mesh.allow_keys({"file", "flat_normals", "smooth_angle"});
    const JsonReader name = mesh.at("file");
    const std::string rel = name.string();
    if (rel.empty()) name.fail("must not be empty");
    ImportOptions import = options_.import;
    import.max_draws = options_.limits.max_draws;
    if (mesh.has("flat_normals")) import.obj_flat_normals = mesh.at("flat_normals").boolean();
    if (import.obj_flat_normals) import.obj_smooth_angle.reset();  // the file's key decides
    if (mesh.has("smooth_angle")) {
        import.obj_smooth_angle = mesh.at("smooth_angle").number_in(0.0, 180.0);
        if (import.obj_flat_normals) mesh.at("smooth_angle").fail("cannot be combined with \"flat_normals\": true");
        import.obj_flat_normals = false;
    }
    // Beneath the scene file's folder (input_files.hpp); opened and read once per distinct file.
    const InputFile& model_file = files_.open_reference(*scene_file_, rel, name.path(), max_model_bytes(rel));

    const CacheKey key{model_file.id, import.obj_flat_normals, import.obj_smooth_angle.value_or(-1.0)};
    auto it = file_cache_.find(key);
    if (it == file_cache_.end()) {
        CachedModel cached;
        ModelStack identity;
        cached.fragment.lighting.lights.clear();
        import_model(files_, model_file, rel, identity, cached.fragment, std::nullopt, import);
        it = file_cache_.emplace(key, std::move(cached)).first;
    }
    CachedModel& model = it->second;
    if (scene_.draws.size() + model.fragment.draws.size() > options_.limits.max_draws)
        mesh.fail("the scene has more than " + std::to_string(options_.limits.max_draws) + " draws");
    if (!model.base) {
        model.base = static_cast<uint32_t>(scene_.meshes.size());
        for (const Mesh& m : model.fragment.meshes) scene_.meshes.push_back(m);
    }
    for (const Draw& d : model.fragment.draws) {
        Draw copy = d;
        copy.mesh += *model.base;
        copy.model = stack_.top() * d.model;
        if (material) copy.material = *material;
        scene_.draws.push_back(copy);
    }
    // The file's lights under this node: positions by the whole matrix, directions by its 3x3
    // and normalized. A light whose direction the transform flattens to nothing (a scale of 0) is
    // left out. Attenuation, range and cone angles are not scaled (as in glTF).
    const glm::dmat4& m = stack_.top();
    const glm::dmat3 a(m);
    const auto turned = [&](const glm::dvec3& d, glm::dvec3& out) {
        const glm::dvec3 t = a * d;
        const double len = glm::length(t);
        if (!(len > 0.0) || !std::isfinite(len)) return false;
        out = t / len;
        return true;
    };
    for (const Light& l : model.fragment.lighting.lights) {
        Light w = l;
        if (l.type == LightType::Directional) {
            if (!turned(l.direction, w.direction)) continue;
        } else {
            w.position = glm::dvec3(m * glm::dvec4(l.position, 1.0));
            if (l.type == LightType::Spot && !turned(l.spot_direction, w.spot_direction)) continue;
        }
        if (scene_.lighting.lights.size() + 1 > kMaxLights)
            mesh.fail("the scene has more than " + std::to_string(kMaxLights) +
                      " lights with those of this model file; at most " + std::to_string(kMaxLights) + " are supported");
        scene_.lighting.lights.push_back(w);
    }
    // Its cameras, placed by this node: the eye by the whole matrix, the axes by its 3x3.
    for (const FileCamera& c : model.fragment.cameras) {
        if (scene_.cameras.size() >= kMaxFileCameras) break;
        FileCamera w = c;
        w.eye = glm::dvec3(m * glm::dvec4(c.eye, 1.0));
        if (!turned(c.forward, w.forward) || !turned(c.up, w.up)) continue;
        scene_.cameras.push_back(w);
    }
}

}  // namespace

Scene load_scene_file(const std::filesystem::path& path, const SceneFileOptions& options) {
    return Loader(path, options).load();
}

}  // namespace lambert
