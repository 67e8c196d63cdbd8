// glTF import. tinygltf parses the JSON and loads the buffers; everything it does not check
// (accessor and buffer view bounds, index ranges, finite values, the node graph) is checked here
// and in scene/gltf_accessors.hpp before any byte is read, so a malformed file ends in an
// InputError, never in a bad read.
//
// Debian ships tinygltf as a compiled library (libtinygltf, built with stb_image), so this file
// only includes the declarations, with the same configuration macros as that build; tinygltf
// decodes no image: base colour textures are lambert's (scene/gltf_textures.hpp).
#include "scene/gltf_import.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <glm/common.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "scene/tinygltf.hpp"

#include "scene/gltf_accessors.hpp"
#include "scene/gltf_classic.hpp"
#include "scene/gltf_fs.hpp"
#include "scene/gltf_prescan.hpp"
#include "scene/gltf_textures.hpp"
#include "scene/input_error.hpp"
#include "scene/limits.hpp"
#include "scene/mesh_tools.hpp"
#include "scene/model_import.hpp"

namespace lambert {

namespace {

constexpr int kMaxNodeDepth = 1000;                // deeper hierarchies are refused (no recursion blow-up)
// ---- the reader ----

class GltfReader {
public:
    GltfReader(const std::string& file, const tinygltf::Model& model, ModelStack& stack, Scene& out,
               std::optional<Material> material, std::size_t max_draws, GltfTextures& textures)
        : file_(file), m_(model), stack_(stack), out_(out), material_(std::move(material)), max_draws_(max_draws),
          textures_(textures), accessors_(file, model) {}

    void run();

private:
    [[noreturn]] void fail(const std::string& what) const { throw InputError(file_ + ": " + what); }

    // Index into out_.meshes of the converted primitive (built once per distinct geometry and
    // shared by every draw of it); nullopt when the primitive has no non-degenerate triangle.
    // `tex`: the texture whose TEXCOORD_n set is read as Mesh::uvs, with its transform (warned
    // about when absent).
    std::optional<uint32_t> primitive_mesh(int mesh, std::size_t prim, const GltfTextureRef* tex);
    std::vector<glm::vec3> vertex_colors(int accessor, std::size_t vertices, const std::string& ctx);
    Draw primitive_draw(const tinygltf::Primitive& prim) const;
    void check_graph(std::vector<int>& roots);
    void apply_transform(const tinygltf::Node& node, int index);
    void add_light(const tinygltf::Node& node, int index);
    void visit_node(int node);    // transform, light and draws of one node, onto the current stack top
    void visit_tree(int root);    // depth-first, children in order, without recursion

    const std::string& file_;
    const tinygltf::Model& m_;
    ModelStack& stack_;
    Scene& out_;
    std::optional<Material> material_;  // replaces every primitive's material when set
    std::size_t max_draws_;
    GltfTextures& textures_;
    // (POSITION, NORMAL, COLOR_0, TEXCOORD_n accessors, its transform, indices, mode) ->
    // out_.meshes index, or -1 (no triangles). Primitives that differ only in material, in one
    // glTF mesh or several, share one Mesh.
    std::map<std::array<int, 7>, int64_t> geometry_;
    std::vector<std::array<double, 6>> uv_transforms_;  // the distinct KHR_texture_transforms
    GltfAccessors accessors_;
};

// Pops, on destruction, every push counted in `pushes` that the walk has not popped yet: keeps
// the ModelStack balanced through throws.
class PushGuard {
public:
    explicit PushGuard(ModelStack& s) : s_(s) {}
    ~PushGuard() {
        for (; pushes > 0; --pushes) s_.pop();
    }
    PushGuard(const PushGuard&) = delete;
    PushGuard& operator=(const PushGuard&) = delete;
    std::size_t pushes = 0;

private:
    ModelStack& s_;
};

const char* mode_name(int mode) {
    switch (mode) {
        case TINYGLTF_MODE_POINTS: return "POINTS";
        case TINYGLTF_MODE_LINE: return "LINES";
        case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
        case TINYGLTF_MODE_LINE_STRIP: return "LINE_STRIP";
        default: return nullptr;
    }
}

// COLOR_0: FLOAT, or normalized UNSIGNED_BYTE / UNSIGNED_SHORT (k / 255, k / 65535), VEC3 or
// VEC4 (alpha dropped: lambert draws opaque surfaces), one per vertex; clamped to [0, 1].
std::vector<glm::vec3> GltfReader::vertex_colors(int accessor, std::size_t vertices, const std::string& ctx) {
    const std::string role = "COLOR_0 of " + ctx;
    if (accessor < 0 || static_cast<std::size_t>(accessor) >= m_.accessors.size())
        fail("accessor " + std::to_string(accessor) + " (" + role + ") does not exist");
    const tinygltf::Accessor& a = m_.accessors[static_cast<std::size_t>(accessor)];
    const bool unorm = a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                        a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !unorm)
        fail("accessor " + std::to_string(accessor) + " (" + role + "): componentType must be FLOAT or normalized "
             "UNSIGNED_BYTE or UNSIGNED_SHORT");
    if (a.type != TINYGLTF_TYPE_VEC3 && a.type != TINYGLTF_TYPE_VEC4)
        fail("accessor " + std::to_string(accessor) + " (" + role + "): type must be VEC3 or VEC4");
    const std::vector<double>& c = accessors_.values(accessor, role, a.type);
    const std::size_t n = a.type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
    if (c.size() != vertices * n)
        fail(ctx + ": COLOR_0 has " + std::to_string(c.size() / n) + " elements, POSITION " + std::to_string(vertices));
    std::vector<glm::vec3> out;
    out.reserve(vertices);
    for (std::size_t i = 0; i < c.size(); i += n)
        out.emplace_back(glm::clamp(glm::dvec3(c[i], c[i + 1], c[i + 2]), 0.0, 1.0));
    return out;
}

std::optional<uint32_t> GltfReader::primitive_mesh(int mesh_index, std::size_t p, const GltfTextureRef* tex) {
    const tinygltf::Mesh& gm = m_.meshes[static_cast<std::size_t>(mesh_index)];
    const tinygltf::Primitive& prim = gm.primitives[p];
    const std::string ctx = "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(p);
    if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP && prim.mode != TINYGLTF_MODE_TRIANGLE_FAN)
        fail(ctx + ": primitive mode " + std::to_string(prim.mode) + " is not a glTF mode");
    const auto pos = prim.attributes.find("POSITION");
    if (pos == prim.attributes.end()) fail(ctx + ": has no POSITION attribute");
    const auto nrm = prim.attributes.find("NORMAL");
    const auto col = prim.attributes.find("COLOR_0");
    const std::string uv_name = tex ? "TEXCOORD_" + std::to_string(tex->texcoord) : "";
    const auto uv = tex ? prim.attributes.find(uv_name) : prim.attributes.end();
    if (tex && uv == prim.attributes.end()) textures_.warn(ctx + ": has no " + uv_name + " for its texture; drawn untextured");
    int transform = -1;
    if (uv != prim.attributes.end()) {
        const auto t = std::find(uv_transforms_.begin(), uv_transforms_.end(), tex->transform);
        transform = static_cast<int>(t - uv_transforms_.begin());
        if (t == uv_transforms_.end()) uv_transforms_.push_back(tex->transform);
    }
    const std::array<int, 7> key = {pos->second, nrm == prim.attributes.end() ? -1 : nrm->second,
                                    col == prim.attributes.end() ? -1 : col->second,
                                    uv == prim.attributes.end() ? -1 : uv->second, transform, prim.indices, prim.mode};
    if (const auto hit = geometry_.find(key); hit != geometry_.end())
        return hit->second < 0 ? std::nullopt : std::optional<uint32_t>(static_cast<uint32_t>(hit->second));

    Mesh mesh;
    mesh.name = gm.name.empty() ? "mesh " + std::to_string(mesh_index) : gm.name;
    if (gm.primitives.size() > 1) mesh.name += " #" + std::to_string(p);
    mesh.positions = accessors_.vec3s(pos->second, "POSITION of " + ctx);

    std::vector<uint32_t> order;  // vertex order before mode conversion
    if (prim.indices >= 0) {
        const int ct = prim.indices < static_cast<int>(m_.accessors.size()) ? m_.accessors[static_cast<std::size_t>(prim.indices)].componentType : 0;
        if (ct != 0 && ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT && ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            fail(ctx + ": indices accessor " + std::to_string(prim.indices) + " componentType " + std::to_string(ct) + " is not UNSIGNED_BYTE/SHORT/INT");
        order = accessors_.indices(prim.indices, "indices of " + ctx);
    } else {
        order.reserve(mesh.positions.size());
        for (std::size_t i = 0; i < mesh.positions.size(); ++i) order.push_back(static_cast<uint32_t>(i));
    }
    if (prim.mode == TINYGLTF_MODE_TRIANGLES) {
        if (order.size() % 3 != 0) fail(ctx + ": TRIANGLES with " + std::to_string(order.size()) + " vertices, not a multiple of 3");
        mesh.indices = std::move(order);
    } else {
        mesh.indices = prim.mode == TINYGLTF_MODE_TRIANGLE_STRIP ? strip_to_list(order) : fan_to_list(order);
    }
    if (nrm != prim.attributes.end()) {
        mesh.normals = accessors_.vec3s(nrm->second, "NORMAL of " + ctx);
        if (mesh.normals.size() != mesh.positions.size())
            fail(ctx + ": NORMAL has " + std::to_string(mesh.normals.size()) + " elements, POSITION " + std::to_string(mesh.positions.size()));
    }
    if (col != prim.attributes.end()) mesh.colors = vertex_colors(col->second, mesh.positions.size(), ctx);
    if (uv != prim.attributes.end()) {  // any component type GltfAccessors::values allows (KHR_mesh_quantization's too)
        const std::vector<double>& t = accessors_.values(uv->second, uv_name + " of " + ctx, TINYGLTF_TYPE_VEC2);
        if (t.size() != 2 * mesh.positions.size())
            fail(ctx + ": " + uv_name + " has " + std::to_string(t.size() / 2) + " elements, POSITION " + std::to_string(mesh.positions.size()));
        const std::array<double, 6>& m = tex->transform;
        for (std::size_t i = 0; i + 1 < t.size(); i += 2)
            mesh.uvs.emplace_back(m[0] * t[i] + m[1] * t[i + 1] + m[2], m[3] * t[i] + m[4] * t[i + 1] + m[5]);
    }
    validate_mesh(mesh, file_ + ": " + ctx);  // index range, normals non-zero (before any indexing)
    drop_degenerate(mesh.indices, mesh.positions);
    if (mesh.normals.empty()) make_flat(mesh);  // the spec's rule for missing normals
    if (mesh.indices.empty()) {
        geometry_[key] = -1;
        return std::nullopt;
    }
    const auto id = static_cast<uint32_t>(out_.meshes.size());
    geometry_[key] = id;
    out_.meshes.push_back(std::move(mesh));
    return id;
}

// The classic material of a glTF material: baseColorFactor (rgb, clamped to [0, 1]) is ambient
// and diffuse, as before; emissiveFactor times KHR_materials_emissive_strength's emissiveStrength
// is the emission; there is no specular term (metallic-roughness has no Phong equivalent). With
// KHR_materials_unlit the surface shows its base colour whatever the lights: emission = base
// colour, ambient = diffuse = specular = 0. The textures are set by visit_node.
Draw GltfReader::primitive_draw(const tinygltf::Primitive& prim) const {
    Draw d;
    if (prim.material >= 0) {
        if (static_cast<std::size_t>(prim.material) >= m_.materials.size()) fail("material " + std::to_string(prim.material) + " does not exist");
        const tinygltf::Material& mat = m_.materials[static_cast<std::size_t>(prim.material)];
        d.material = classic_material(mat, file_ + ": material " + std::to_string(prim.material));
        d.double_sided = mat.doubleSided;
    }
    if (material_) d.material = *material_;
    return d;
}

// Every node has at most one parent and the parent links have no cycle; fills `roots` with the
// default scene's nodes (or, without scenes, every node that has no parent).
void GltfReader::check_graph(std::vector<int>& roots) {
    const std::size_t n = m_.nodes.size();
    std::vector<int> parent(n, -1);
    for (std::size_t i = 0; i < n; ++i)
        for (const int c : m_.nodes[i].children) {
            if (c < 0 || static_cast<std::size_t>(c) >= n) fail("node " + std::to_string(i) + ": child " + std::to_string(c) + " does not exist");
            if (parent[static_cast<std::size_t>(c)] != -1)
                fail("node " + std::to_string(c) + " has more than one parent (nodes " + std::to_string(parent[static_cast<std::size_t>(c)]) +
                     " and " + std::to_string(i) + "); the node hierarchy must be a tree");
            parent[static_cast<std::size_t>(c)] = static_cast<int>(i);
        }
    // Follow each parent chain; meeting a node of the chain being walked means a cycle. O(n).
    std::vector<uint8_t> state(n, 0);  // 0 unseen, 1 on the current chain, 2 known acyclic
    for (std::size_t start = 0; start < n; ++start) {
        int v = static_cast<int>(start);
        while (v != -1 && state[static_cast<std::size_t>(v)] == 0) {
            state[static_cast<std::size_t>(v)] = 1;
            v = parent[static_cast<std::size_t>(v)];
        }
        if (v != -1 && state[static_cast<std::size_t>(v)] == 1) fail("node " + std::to_string(v) + " is its own ancestor (a cycle in the node hierarchy)");
        for (v = static_cast<int>(start); v != -1 && state[static_cast<std::size_t>(v)] == 1; v = parent[static_cast<std::size_t>(v)])
            state[static_cast<std::size_t>(v)] = 2;
    }
    roots.clear();
    if (m_.scenes.empty()) {
        for (std::size_t i = 0; i < n; ++i)
            if (parent[i] == -1) roots.push_back(static_cast<int>(i));
        return;
    }
    const int s = m_.defaultScene < 0 ? 0 : m_.defaultScene;
    if (static_cast<std::size_t>(s) >= m_.scenes.size()) fail("default scene " + std::to_string(s) + " does not exist");
    std::vector<bool> listed(n, false);
    for (const int r : m_.scenes[static_cast<std::size_t>(s)].nodes) {
        const std::string ctx = "scene " + std::to_string(s) + ": node " + std::to_string(r);
        if (r < 0 || static_cast<std::size_t>(r) >= n) fail(ctx + " does not exist");
        if (parent[static_cast<std::size_t>(r)] != -1) fail(ctx + " is not a root (its parent is node " + std::to_string(parent[static_cast<std::size_t>(r)]) + ")");
        if (listed[static_cast<std::size_t>(r)]) fail(ctx + " is listed twice");
        listed[static_cast<std::size_t>(r)] = true;
        roots.push_back(r);
    }
}

bool all_finite(const std::vector<double>& v) {
    for (const double x : v)
        if (!std::isfinite(x)) return false;
    return true;
}

// The node's local transform, post-multiplied onto the stack: matrix, or T * R * S.
void GltfReader::apply_transform(const tinygltf::Node& node, int index) {
    const std::string ctx = "node " + std::to_string(index);
    if (!all_finite(node.matrix) || !all_finite(node.translation) || !all_finite(node.rotation) || !all_finite(node.scale))
        fail(ctx + ": transform is not finite");
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16) fail(ctx + ": matrix must have 16 numbers");
        // glTF node matrices are affine (the specification: "must be decomposable to TRS"). A
        // projective last row would break the normal matrix, the mirrored-winding test and
        // the near-plane test of closed-mesh culling, which all read the upper 3x3.
        const auto& m = node.matrix;  // column-major: the last row is elements 3, 7, 11, 15
        if (m[3] != 0.0 || m[7] != 0.0 || m[11] != 0.0 || m[15] != 1.0)
            fail(ctx + ": matrix is not affine (its last row must be 0 0 0 1)");
        stack_.multiply(glm::make_mat4(node.matrix.data()));  // column-major, like glm
        return;
    }
    if (!node.translation.empty()) {
        if (node.translation.size() != 3) fail(ctx + ": translation must have 3 numbers");
        stack_.translate(glm::make_vec3(node.translation.data()));
    }
    if (!node.rotation.empty()) {
        if (node.rotation.size() != 4) fail(ctx + ": rotation must have 4 numbers");
        const auto& r = node.rotation;  // glTF order x, y, z, w
        glm::dquat q(r[3], r[0], r[1], r[2]);
        const double len = glm::length(q);
        if (!(len > 1e-12)) fail(ctx + ": rotation quaternion is zero");
        stack_.multiply(glm::mat4_cast(q / len));
    }
    if (!node.scale.empty()) {
        if (node.scale.size() != 3) fail(ctx + ": scale must have 3 numbers");
        stack_.scale(glm::make_vec3(node.scale.data()));
    }
}

// KHR_lights_punctual: the light of the node, if it has one (gltf_classic.hpp converts it).
void GltfReader::add_light(const tinygltf::Node& node, int index) {
    const auto ext = node.extensions.find("KHR_lights_punctual");
    if (ext == node.extensions.end() || !ext->second.IsObject() || !ext->second.Has("light")) return;
    const std::string nctx = "node " + std::to_string(index) + ": KHR_lights_punctual light";
    const tinygltf::Value& v = ext->second.Get("light");
    if (!v.IsInt() || v.GetNumberAsInt() < 0 || static_cast<std::size_t>(v.GetNumberAsInt()) >= m_.lights.size())
        fail(nctx + " does not refer to an existing light");
    // Before the light is built: each node that uses a light makes one, so a small file could ask
    // for millions.
    if (out_.lighting.lights.size() >= kMaxLights)
        fail("more than " + std::to_string(kMaxLights) + " KHR_lights_punctual lights (each node using one counts); at most " +
             std::to_string(kMaxLights) + " are supported");
    const int li = v.GetNumberAsInt();
    out_.lighting.lights.push_back(classic_light(m_.lights[static_cast<std::size_t>(li)], stack_.top(),
                                                 file_ + ": KHR_lights_punctual light " + std::to_string(li) +
                                                     " (used by node " + std::to_string(index) + ")"));
}

void GltfReader::visit_node(int index) {
    const tinygltf::Node& node = m_.nodes[static_cast<std::size_t>(index)];
    apply_transform(node, index);
    add_light(node, index);
    if (node.camera >= 0) {  // placed by this node (gltf_classic.hpp); the first kMaxFileCameras kept
        if (static_cast<std::size_t>(node.camera) >= m_.cameras.size())
            fail("node " + std::to_string(index) + ": camera " + std::to_string(node.camera) + " does not exist");
        if (out_.cameras.size() < kMaxFileCameras)
            out_.cameras.push_back(file_camera(m_.cameras[static_cast<std::size_t>(node.camera)], stack_.top()));
    }
    if (node.mesh >= 0) {
        if (static_cast<std::size_t>(node.mesh) >= m_.meshes.size())
            fail("node " + std::to_string(index) + ": mesh " + std::to_string(node.mesh) + " does not exist");
        const tinygltf::Mesh& mesh = m_.meshes[static_cast<std::size_t>(node.mesh)];
        if (mesh.primitives.empty()) fail("mesh " + std::to_string(node.mesh) + " has no primitives (or they are not an array)");
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            const GltfMaterialMaps tex = material_ ? GltfMaterialMaps{} : textures_.maps(mesh.primitives[p].material);
            const std::optional<uint32_t> id = primitive_mesh(node.mesh, p, tex.uv());
            if (!id) continue;  // no triangles to draw
            if (out_.draws.size() >= max_draws_)  // before the draws are made: 3,000 nodes x 3,000 primitives is small
                fail("the file makes more than " + std::to_string(max_draws_) +
                     " draws (node x primitive instances); at most that many are allowed");
            Draw d = primitive_draw(mesh.primitives[p]);
            d.mesh = *id;
            d.model = stack_.top();
            if (!out_.meshes[*id].uvs.empty()) tex.apply(d);
            out_.draws.push_back(d);
        }
    }
}

// The walk keeps its own stack (a hierarchy 1,000 deep would otherwise be 1,000 native frames,
// too many under a sanitizer's large frames). Entering a node pushes the ModelStack; the matching
// leave step pops it. Draws come out in the order of a recursive pre-order walk.
void GltfReader::visit_tree(int root) {
    struct Step {
        int node;   // -1: leave the node entered last
        int depth;
    };
    PushGuard guard(stack_);
    std::vector<Step> todo{{root, 0}};
    while (!todo.empty()) {
        const Step step = todo.back();
        todo.pop_back();
        if (step.node < 0) {
            stack_.pop();
            --guard.pushes;
            continue;
        }
        if (step.depth > kMaxNodeDepth) fail("node hierarchy is deeper than " + std::to_string(kMaxNodeDepth) + " levels");
        stack_.push();
        ++guard.pushes;
        visit_node(step.node);
        todo.push_back({-1, step.depth});
        const std::vector<int>& children = m_.nodes[static_cast<std::size_t>(step.node)].children;
        for (auto c = children.rbegin(); c != children.rend(); ++c) todo.push_back({*c, step.depth + 1});
    }
}

// Required extensions that the import handles or that only concern what it ignores (textures,
// material models beyond the base colour). Any other required extension changes the geometry
// (e.g. Draco or meshopt compression) and is refused.
bool extension_ok(const std::string& name) {
    static const char* const known[] = {"KHR_lights_punctual", "KHR_mesh_quantization", "KHR_texture_transform",
                                        "KHR_texture_basisu", "EXT_texture_webp"};
    for (const char* k : known)
        if (name == k) return true;
    return name.rfind("KHR_materials_", 0) == 0;
}

void GltfReader::run() {
    for (const std::string& ext : m_.extensionsRequired)
        if (!extension_ok(ext)) fail("requires the glTF extension " + ext + ", which lambert does not support");
    // Refuse point and line primitives anywhere in the file (one policy for the whole file).
    for (std::size_t i = 0; i < m_.meshes.size(); ++i)
        for (std::size_t p = 0; p < m_.meshes[i].primitives.size(); ++p)
            if (const char* name = mode_name(m_.meshes[i].primitives[p].mode))
                fail("mesh " + std::to_string(i) + " primitive " + std::to_string(p) + ": primitive mode " + name +
                     " is not supported: lambert draws triangles only");
    std::vector<int> roots;
    check_graph(roots);
    for (const int r : roots) visit_tree(r);
    if (out_.draws.empty()) fail("nothing to draw: the scene has no node with a triangle mesh");
}

}  // namespace

void import_gltf(InputFiles& files, const InputFile& file, ModelStack& stack, Scene& out, std::optional<Material> material,
                 std::size_t max_draws) {
    const std::string& name = file.name;
    const std::string& bytes = *file.bytes;
    const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
    const char* json = bytes.data();
    std::size_t json_size = bytes.size();
    if (binary) {
        check_glb(bytes, name);
        json = bytes.data() + 20;
        json_size = read_u32(bytes, 12);
    }
    check_json_depth(json, json_size, name);

    GltfFsContext fs{files, file, image_only_uris(json, json_size), {}, 0};
    GltfEmbeddedImages embedded;
    embedded.budget = files.limits().max_bytes;
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&capture_gltf_image, &embedded);
    loader.SetFsCallbacks(gltf_fs_callbacks(fs));
    tinygltf::Model model;
    std::string err, warn;  // warnings (e.g. a texture image not read) do not stop the import
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const auto size = static_cast<unsigned int>(bytes.size());
    const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, data, size, kGltfBaseMark)
                           : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), size, kGltfBaseMark);
    if (!fs.refusal.empty()) throw InputError(fs.refusal);  // confinement or budget: its own words
    if (embedded.over_budget)
        throw InputError(name + ": the images of data: URIs hold more than " + std::to_string(embedded.budget) +
                         " bytes (--max-input-bytes)");
    if (!ok) throw InputError(name + ": " + one_line(err, "tinygltf reported an unspecified error"));
    GltfTextures textures(files, file, model, embedded, out);
    textures.prefetch();
    GltfReader(name, model, stack, out, std::move(material), max_draws, textures).run();
}

}  // namespace lambert
