// OBJ import. scene/obj_parse.hpp parses the text (every polygon whole); this file checks every
// index, triangulates by ear clipping and computes normals.
#include "scene/obj_import.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <glm/geometric.hpp>

#include "io/huge_pages.hpp"
#include "io/optional_thread.hpp"
#include "io/pages_ahead.hpp"
#include "scene/input_error.hpp"
#include "scene/mesh_tools.hpp"
#include "scene/model_import.hpp"
#include "scene/obj_parse.hpp"
#include "scene/obj_textures.hpp"

namespace lambert {

namespace {

// A vertex key of a textured bucket: the untextured key and the corner's texcoord index.
struct UvKey {
    uint64_t key;
    int texcoord;
    bool operator==(const UvKey&) const = default;
};
struct UvKeyHash {
    std::size_t operator()(const UvKey& k) const { return std::hash<uint64_t>()(k.key * 0x9E3779B97F4A7C15ull ^ uint64_t(uint32_t(k.texcoord))); }
};

// One output mesh being filled: one (shape, material) pair.
struct Bucket {
    Mesh mesh;
    int material = -1;
    const ObjMaterialTexture* texture = nullptr;  // set when a map of the material is drawn: the mesh gets uvs
    std::size_t missing_uv_face = 0;              // 1-based: the first face of a textured bucket without vt
    std::unordered_map<uint64_t, uint32_t> vertex_of;  // dedup key -> vertex in mesh, unless in ObjBuilder::first_
    std::unordered_map<UvKey, uint32_t, UvKeyHash> uv_vertex_of;  // textured buckets: (key, texcoord) -> vertex
    std::vector<std::pair<uint32_t, uint32_t>> smoothed;  // (vertex, welded smooth vertex)
    std::vector<std::pair<uint32_t, std::size_t>> creased;  // (vertex, corner of the welded triangles)
};

// The normal of a flat triangle: its area normal, normalized (0 0 1 where the area is 0).
glm::vec3 flat_normal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 n = area_normal(a, b, c);
    return glm::length(n) > 0.0 ? glm::vec3(glm::normalize(n)) : glm::vec3(0, 0, 1);
}

// Shapes of at least this many faces, all flat triangles, are built on two threads.
constexpr std::size_t kTwoThreadFaces = std::size_t{1} << 14;

class ObjBuilder {
public:
    // `textures`: per material of the file, how its faces read their texture (texture -1: untextured).
    ObjBuilder(const std::string& file, const tinyobj::attrib_t& attrib, const ObjFacts& facts, const ImportOptions& o,
               const std::vector<ObjMaterialTexture>& textures)
        : file_(file), a_(attrib), facts_(facts), flat_(o.obj_flat_normals), crease_(o.obj_smooth_angle), textures_(textures) {}

    void add_shape(const tinyobj::shape_t& shape, std::vector<Bucket>& out);
    // Per welded vertex (smooth groups), or per corner of the welded triangles (a crease angle).
    std::vector<glm::vec3> welded_normals() const {
        return crease_ ? crease_normals(weld_pos_, weld_tris_, *crease_) : smooth_normals(weld_pos_, weld_tris_);
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throw InputError(file_ + ": " + what); }
    glm::vec3 position(int v) const {
        const auto i = static_cast<std::size_t>(v) * 3;
        return {a_.vertices[i], a_.vertices[i + 1], a_.vertices[i + 2]};
    }
    void add_flat_triangles(const tinyobj::shape_t& shape, const std::string& ctx, std::vector<Bucket>& out);
    uint32_t emit(std::vector<Bucket>& out, std::size_t bucket, const tinyobj::index_t& idx, uint64_t key,
                  int64_t smooth, const glm::vec3& normal);
    uint32_t emit_textured(Bucket& b, const tinyobj::index_t& idx, uint64_t key, int64_t smooth, const glm::vec3& normal);
    uint32_t weld(const tinyobj::index_t& idx, unsigned group);

    const std::string& file_;
    const tinyobj::attrib_t& a_;
    const ObjFacts& facts_;
    bool flat_;
    std::optional<double> crease_;  // auto-smooth: one welded vertex per position, normals per corner
    const std::vector<ObjMaterialTexture>& textures_;
    // Dedup without a hash lookup for the common case: per file vertex, the first (bucket, key)
    // that used it and the vertex it got; later keys of the same file vertex go to the maps.
    struct FirstUse {
        uint64_t key = 0;  // 0: unused (no key is 0)
        std::size_t bucket = 0;
        uint32_t vertex = 0;
    };
    std::vector<FirstUse> first_;
    struct FirstWeld {
        uint64_t key = 0;  // 0: unused
        uint32_t welded = 0;
    };
    std::vector<FirstWeld> first_weld_;
    std::unordered_map<uint64_t, uint32_t> weld_of_;  // (vertex, smoothing group) -> welded vertex, unless in first_weld_
    std::vector<glm::dvec3> polygon_;
    std::vector<glm::vec3> weld_pos_;
    std::vector<uint32_t> weld_tris_;  // triangles of the smooth faces, in welded vertices
};

// The bucket's vertex for `key` (new if unseen, or always new with key == 0). Vertices are
// numbered in the order their key is first seen in the bucket.
uint32_t ObjBuilder::emit(std::vector<Bucket>& out, std::size_t bucket, const tinyobj::index_t& idx, uint64_t key,
                          int64_t smooth, const glm::vec3& normal) {
    Bucket& b = out[bucket];
    if (b.texture) return emit_textured(b, idx, key, smooth, normal);
    FirstUse* first = nullptr;
    if (key != 0) {
        if (first_.empty()) first_.resize(a_.vertices.size() / 3);
        FirstUse& f = first_[static_cast<std::size_t>(idx.vertex_index)];
        if (f.key == key && f.bucket == bucket) return f.vertex;
        if (f.key == 0) first = &f;
        else if (const auto it = b.vertex_of.find(key); it != b.vertex_of.end()) return it->second;
    }
    const auto v = static_cast<uint32_t>(b.mesh.positions.size());
    b.mesh.positions.push_back(position(idx.vertex_index));
    b.mesh.normals.push_back(normal);
    if (smooth >= 0) b.smoothed.emplace_back(v, static_cast<uint32_t>(smooth));
    if (first) *first = {key, bucket, v};
    else if (key != 0) b.vertex_of.emplace(key, v);
    return v;
}

// emit for a textured bucket: vertices keyed by (key, texcoord index) too, each with its uv (a
// corner without a usable vt gets (0, 0) and marks the bucket, which is then drawn untextured).
uint32_t ObjBuilder::emit_textured(Bucket& b, const tinyobj::index_t& idx, uint64_t key, int64_t smooth,
                                   const glm::vec3& normal) {
    const int nt = static_cast<int>(a_.texcoords.size() / 2);
    const int t = idx.texcoord_index >= 0 && idx.texcoord_index < nt ? idx.texcoord_index : -1;
    if (key != 0)
        if (const auto it = b.uv_vertex_of.find({key, t}); it != b.uv_vertex_of.end()) return it->second;
    const auto v = static_cast<uint32_t>(b.mesh.positions.size());
    b.mesh.positions.push_back(position(idx.vertex_index));
    b.mesh.normals.push_back(normal);
    glm::vec2 uv(0.0f);
    if (t >= 0) {
        const double u = a_.texcoords[2 * std::size_t(t)], w = a_.texcoords[2 * std::size_t(t) + 1];
        if (!std::isfinite(u) || !std::isfinite(w))
            fail("texture coordinate " + std::to_string(t + 1) + " is not finite (NaN or infinity)");
        uv = obj_uv(u, w, *b.texture);
    }
    b.mesh.uvs.push_back(uv);
    if (smooth >= 0) b.smoothed.emplace_back(v, static_cast<uint32_t>(smooth));
    if (key != 0) b.uv_vertex_of.emplace(UvKey{key, t}, v);
    return v;
}

// The welded smooth vertex of (file vertex, smoothing group), new if unseen.
uint32_t ObjBuilder::weld(const tinyobj::index_t& idx, unsigned group) {
    const auto v = static_cast<uint64_t>(idx.vertex_index);
    const uint64_t key = (v << 32) | group;  // group > 0 here, so key > 0
    if (first_weld_.empty()) first_weld_.resize(a_.vertices.size() / 3);
    FirstWeld& f = first_weld_[v];
    if (f.key == key) return f.welded;
    if (f.key != 0) {
        const auto [w, fresh] = weld_of_.try_emplace(key, static_cast<uint32_t>(weld_pos_.size()));
        if (fresh) weld_pos_.push_back(position(idx.vertex_index));
        return w->second;
    }
    f = {key, static_cast<uint32_t>(weld_pos_.size())};
    weld_pos_.push_back(position(idx.vertex_index));
    return f.welded;
}

void ObjBuilder::add_shape(const tinyobj::shape_t& shape, std::vector<Bucket>& out) {
    const tinyobj::mesh_t& m = shape.mesh;
    const std::string ctx = "object '" + quote_input(shape.name) + "'";
    std::size_t total = 0;
    for (const unsigned char n : m.num_face_vertices) total += n;
    if (total != m.indices.size() || m.material_ids.size() != m.num_face_vertices.size() ||
        m.smoothing_group_ids.size() != m.num_face_vertices.size())
        fail(ctx + ": a face has more than 255 vertices (tinyobjloader's limit)");
    const auto nv = static_cast<int64_t>(a_.vertices.size() / 3), nn = static_cast<int64_t>(a_.normals.size() / 3);
    std::map<int, std::size_t> bucket_of;  // material -> index into out (this shape only)
    // A shape of one material becomes one mesh: room for its triangles' corners (a bound on its
    // vertices too) before the first is written.
    std::size_t corners = 0;
    for (const unsigned char n : m.num_face_vertices)
        if (n >= 3) corners += 3 * (std::size_t(n) - 2);
    const bool one_material = std::adjacent_find(m.material_ids.begin(), m.material_ids.end(), std::not_equal_to<>()) ==
                              m.material_ids.end();
    // Every corner a vertex of its own with a computed flat normal: no face has normals, every face is flat.
    const bool all_flat = a_.normals.empty() && !crease_ && (flat_ || !facts_.smoothing_groups);
    const std::size_t faces = m.num_face_vertices.size();
    if (one_material && all_flat && faces >= kTwoThreadFaces && corners == 3 * faces &&
        std::all_of(m.num_face_vertices.begin(), m.num_face_vertices.end(), [](unsigned char n) { return n == 3; })) {
        const int material = m.material_ids[0];
        if (material < 0 || static_cast<std::size_t>(material) >= textures_.size() ||
            textures_[static_cast<std::size_t>(material)].texture < 0)
            return add_flat_triangles(shape, ctx, out);
    }

    std::optional<PagesAhead> ahead;  // joined when the shape is done (or fails)
    std::size_t first = 0;
    for (std::size_t f = 0; f < m.num_face_vertices.size(); first += m.num_face_vertices[f], ++f) {
        const std::size_t count = m.num_face_vertices[f];
        if (count < 3) continue;  // tinyobjloader already drops these with a warning
        const tinyobj::index_t* face = m.indices.data() + first;
        bool has_normals = true;
        std::vector<glm::dvec3>& polygon = polygon_;
        polygon.clear();
        for (std::size_t k = 0; k < count; ++k) {
            if (face[k].vertex_index < 0 || face[k].vertex_index >= nv)
                fail(ctx + " face " + std::to_string(f + 1) + ": vertex index " + std::to_string(face[k].vertex_index + 1) + " is out of range (the file has " +
                     std::to_string(nv) + " vertices)");
            // A face whose normal references are missing or dangling gets computed normals.
            has_normals = has_normals && face[k].normal_index >= 0 && face[k].normal_index < nn;
            polygon.emplace_back(position(face[k].vertex_index));
        }
        const int material = m.material_ids[f];
        auto [slot, added] = bucket_of.try_emplace(material, out.size());
        if (added) {
            Bucket b;
            b.material = material;
            b.mesh.name = shape.name;
            if (material >= 0 && static_cast<std::size_t>(material) < textures_.size() &&
                textures_[static_cast<std::size_t>(material)].uvs())
                b.texture = &textures_[static_cast<std::size_t>(material)];
            if (one_material) {
                reserve_huge(b.mesh.positions, corners);
                reserve_huge(b.mesh.normals, corners);
                reserve_huge(b.mesh.indices, corners);
                if (b.texture) reserve_huge(b.mesh.uvs, corners);
                // The pages of what will be written for certain, cleared on another core meanwhile:
                // the indices, and where every corner is a vertex of its own (no face has normals,
                // every face is flat) the vertex streams too.
                std::vector<PagesAhead::Range> fill = {{b.mesh.indices.data(), corners * sizeof(uint32_t)}};
                if (all_flat) {
                    fill.push_back({b.mesh.positions.data(), corners * sizeof(glm::vec3)});
                    fill.push_back({b.mesh.normals.data(), corners * sizeof(glm::vec3)});
                    if (b.texture) fill.push_back({b.mesh.uvs.data(), corners * sizeof(glm::vec2)});
                }
                ahead.emplace(std::move(fill));
            }
            out.push_back(std::move(b));
        }
        const std::size_t bi = slot->second;
        Bucket& b = out[bi];
        if (b.texture && b.missing_uv_face == 0) {
            const int nt = static_cast<int>(a_.texcoords.size() / 2);
            for (std::size_t k = 0; k < count; ++k)
                if (face[k].texcoord_index < 0 || face[k].texcoord_index >= nt) b.missing_uv_face = f + 1;
        }
        // Computed normals: smooth within the face's smoothing group, flat for `s off`/`s 0` faces
        // and for every face of a file without `s`; flat everywhere with the flat option; with a
        // crease angle, one group for the whole file, normals per corner.
        const unsigned group = crease_ ? 1u : facts_.smoothing_groups ? m.smoothing_group_ids[f] : 0u;
        const bool flat = !has_normals && (flat_ || group == 0);
        static constexpr uint32_t kTriangle[3] = {0, 1, 2};
        std::vector<uint32_t> clipped;
        if (count > 3) clipped = triangulate_polygon(polygon);
        const std::span<const uint32_t> tris = count > 3 ? std::span<const uint32_t>(clipped) : std::span<const uint32_t>(kTriangle);
        for (std::size_t t = 0; t < tris.size(); t += 3) {
            const tinyobj::index_t* c[3] = {&face[tris[t]], &face[tris[t + 1]], &face[tris[t + 2]]};
            const glm::vec3 face_normal =
                flat ? flat_normal(polygon[tris[t]], polygon[tris[t + 1]], polygon[tris[t + 2]]) : glm::vec3(0, 0, 1);
            uint32_t welded[3] = {0, 0, 0};
            for (int k = 0; k < 3; ++k) {
                const tinyobj::index_t& idx = *c[k];
                const auto v = static_cast<uint64_t>(idx.vertex_index);
                if (has_normals) {
                    const auto ni = static_cast<std::size_t>(idx.normal_index) * 3;
                    const glm::vec3 n(a_.normals[ni], a_.normals[ni + 1], a_.normals[ni + 2]);
                    // Key: vertex and normal index (+1 so that no key is 0), top bit clear.
                    b.mesh.indices.push_back(emit(out, bi, idx, ((v << 31) | static_cast<uint64_t>(idx.normal_index)) + 1, -1, n));
                } else if (flat) {
                    b.mesh.indices.push_back(emit(out, bi, idx, 0, -1, face_normal));
                } else {
                    const uint32_t w = weld(idx, group);
                    welded[k] = w;
                    if (crease_) {  // a vertex of its own, its normal that of its corner
                        const uint32_t own = emit(out, bi, idx, 0, -1, glm::vec3(0, 0, 1));
                        out[bi].creased.emplace_back(own, weld_tris_.size() + std::size_t(k));
                        out[bi].mesh.indices.push_back(own);
                    } else {
                        b.mesh.indices.push_back(emit(out, bi, idx, (uint64_t{1} << 63) | w, w, glm::vec3(0, 0, 1)));
                    }
                }
            }
            if (!has_normals && !flat) {
                if (weld_tris_.empty()) reserve_huge(weld_tris_, corners);
                weld_tris_.insert(weld_tris_.end(), welded, welded + 3);
            }
        }
    }
}

// add_shape for a shape of flat triangles in one untextured material: corner k of face f is
// vertex 3f + k, so the streams do not depend on each other: the normals are computed on a second
// thread while this one writes the positions and indices. The mesh is the one add_shape's loop
// writes, vertex for vertex (test_obj_parse compares them), and so is the first error.
void ObjBuilder::add_flat_triangles(const tinyobj::shape_t& shape, const std::string& ctx, std::vector<Bucket>& out) {
    const tinyobj::mesh_t& m = shape.mesh;
    const auto nv = static_cast<int64_t>(a_.vertices.size() / 3);
    for (std::size_t c = 0; c < m.indices.size(); ++c)
        if (m.indices[c].vertex_index < 0 || m.indices[c].vertex_index >= nv)
            fail(ctx + " face " + std::to_string(c / 3 + 1) + ": vertex index " + std::to_string(m.indices[c].vertex_index + 1) +
                 " is out of range (the file has " + std::to_string(nv) + " vertices)");
    Bucket b;
    b.material = m.material_ids[0];
    b.mesh.name = shape.name;
    const std::size_t corners = m.indices.size();
    reserve_huge(b.mesh.positions, corners);
    reserve_huge(b.mesh.normals, corners);
    reserve_huge(b.mesh.indices, corners);
    {
        const PagesAhead ahead({{b.mesh.indices.data(), corners * sizeof(uint32_t)},
                                {b.mesh.positions.data(), corners * sizeof(glm::vec3)},
                                {b.mesh.normals.data(), corners * sizeof(glm::vec3)}});
        std::vector<glm::vec3>& normals = b.mesh.normals;
        run_both(
            [&] {
                for (std::size_t c = 0; c < corners; ++c) {
                    b.mesh.positions.push_back(position(m.indices[c].vertex_index));
                    b.mesh.indices.push_back(static_cast<uint32_t>(c));
                }
            },
            [&] {
                for (std::size_t c = 0; c < corners; c += 3) {
                    const tinyobj::index_t* face = m.indices.data() + c;
                    const glm::vec3 n = flat_normal(position(face[0].vertex_index), position(face[1].vertex_index),
                                                    position(face[2].vertex_index));
                    normals.insert(normals.end(), 3, n);
                }
            });
    }
    out.push_back(std::move(b));
}

// One .mtl colour statement: finite, each component clamped to [0, hi].
glm::dvec3 mtl_colour(const tinyobj::real_t* v, const char* key, double hi, const tinyobj::material_t& mat,
                      const std::string& file) {
    glm::dvec3 out;
    for (int c = 0; c < 3; ++c) {
        if (!std::isfinite(v[c])) throw InputError(file + ": material '" + quote_input(mat.name) + "': " + key + " is not finite");
        out[c] = std::clamp(static_cast<double>(v[c]), 0.0, hi);
    }
    return out;
}

// The classic material of an .mtl material:
//  - Kd is the diffuse colour. tinyobjloader leaves Kd at 0 when absent: a black material with a
//    diffuse texture (which is ignored) most likely means "colour from the texture", so it keeps
//    the default.
//  - Ka is the ambient colour, except that an all-zero Ka means ambient = Kd: tinyobjloader reads
//    an absent Ka as 0 0 0, and exporters write "Ka 0 0 0" by habit, so this keeps the colour
//    (ambient = diffuse) that lambert has always drawn.
//  - Ks and Ns (the specular colour and exponent) only count when illum >= 2: illum 0 and 1 mean
//    no highlight in the MTL specification (and tinyobjloader's default illum is 0).
//  - Ke is the emission.
// Ka, Kd, Ks are clamped to [0, 1], Ke to [0, 1e6] (an intensity, as in scene files); every value
// must be finite and Ns >= 0.
//  - With its map_Kd drawn (`textured`), an absent or all-zero Kd is white: the texels are the
//    colour.
Material mtl_material(const tinyobj::material_t& mat, const std::string& file, bool has_kd, bool textured) {
    Material m;
    const bool textured_only = mat.diffuse[0] == 0 && mat.diffuse[1] == 0 && mat.diffuse[2] == 0 &&
                               !mat.diffuse_texname.empty();
    if (textured && (!has_kd || textured_only)) m.diffuse = glm::dvec3(1.0);
    else if (!textured_only) m.diffuse = mtl_colour(mat.diffuse, "Kd", 1.0, mat, file);
    m.ambient = mtl_colour(mat.ambient, "Ka", 1.0, mat, file);
    if (m.ambient == glm::dvec3(0.0)) m.ambient = m.diffuse;
    const glm::dvec3 ks = mtl_colour(mat.specular, "Ks", 1.0, mat, file);
    if (!std::isfinite(mat.shininess)) throw InputError(file + ": material '" + quote_input(mat.name) + "': Ns is not finite");
    if (mat.shininess < 0) throw InputError(file + ": material '" + quote_input(mat.name) + "': Ns must be >= 0");
    if (mat.illum >= 2) {
        m.specular = ks;
        m.shininess = static_cast<double>(mat.shininess);
    }
    m.emission = mtl_colour(mat.emission, "Ke", 1e6, mat, file);
    return m;
}

// A drawn map_Ke or map_Ks multiplies Ke or Ks; where that colour is black (tinyobjloader reads
// an absent Ke or Ks as 0 0 0, and Ks counts only with illum >= 2) the map changes nothing and the
// renderer leaves it out. Say so, naming the map's line, rather than drop it silently.
void warn_black_maps(const MtlMaps& maps, const Draw& d, std::vector<std::string>& warnings) {
    const auto line = [&](const std::optional<MtlMap>& m, const char* key) {
        return maps.mtl_name + ": line " + std::to_string(m->line) + ": " + key;
    };
    if (d.emission_texture >= 0 && maps.ke && d.material.emission == glm::dvec3(0.0))
        warnings.push_back(line(maps.ke, "map_Ke") + " multiplies Ke, which is 0 0 0 (an absent Ke reads as 0 0 0): the map "
                                                     "draws nothing (write Ke 1 1 1 for its texels to be the emission)");
    if (d.specular_texture >= 0 && maps.ks && d.material.specular == glm::dvec3(0.0))
        warnings.push_back(line(maps.ks, "map_Ks") + " multiplies Ks, which is 0 0 0 or not drawn (illum below 2): the map "
                                                     "draws nothing (write Ks 1 1 1 and illum 2 for its texels to be the specular colour)");
}

}  // namespace

void import_obj(InputFiles& files, const InputFile& obj, Scene& out, const glm::dmat4& model,
                std::optional<Material> material, const ImportOptions& options) {
    const std::string& file = obj.name;
    std::string_view text = *obj.bytes;
    if (text.size() >= 2 && ((text[0] == '\xFE' && text[1] == '\xFF') || (text[0] == '\xFF' && text[1] == '\xFE')))
        throw InputError(file + ": the file is UTF-16 encoded; OBJ files must be ASCII or UTF-8");
    if (text.find('\0') != std::string::npos)
        throw InputError(file + ": the file contains NUL bytes; it is not an OBJ text file");
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte order mark
    std::optional<ObjText> fast = parse_obj_fast(text, files, obj, options.max_draws);
    const ObjText parsed = fast ? std::move(*fast) : parse_obj_reference(text, file, files, obj, options.max_draws);
    const tinyobj::attrib_t& attrib = parsed.attrib;
    const std::vector<tinyobj::shape_t>& shapes = parsed.shapes;
    const std::vector<tinyobj::material_t>& materials = parsed.materials;
    const ObjFacts& facts = parsed.facts;

    // prepare_text checked the numbers already; this guards against parser surprises.
    for (std::size_t i = 0; i < attrib.vertices.size(); ++i)
        if (!std::isfinite(attrib.vertices[i]))
            throw InputError(file + ": vertex " + std::to_string(i / 3 + 1) + " is not finite (NaN or infinity)");
    for (std::size_t i = 0; i < attrib.normals.size(); ++i)
        if (!std::isfinite(attrib.normals[i]))
            throw InputError(file + ": normal " + std::to_string(i / 3 + 1) + " is not finite (NaN or infinity)");

    // The texture maps of the materials that faces use (and the scene file's material replaces
    // none), resolved before the faces are built: a textured material's vertices get uvs.
    std::vector<ObjMaterialTexture> textures(materials.size());
    if (!material) {
        std::vector<char> used(materials.size(), 0);
        for (const tinyobj::shape_t& shape : shapes)
            for (const int id : shape.mesh.material_ids)
                if (id >= 0 && static_cast<std::size_t>(id) < used.size()) used[static_cast<std::size_t>(id)] = 1;
        ObjTextures maps(files, out);
        for (std::size_t i = 0; i < materials.size(); ++i)
            if (used[i] && i < parsed.material_maps.size()) {
                try {
                    textures[i] = maps.resolve(parsed.material_maps[i]);
                } catch (const InputError& e) {  // named by the .mtl and line: say which model it is for
                    throw InputError(file + ": material '" + quote_input(materials[i].name) + "': " + e.what());
                }
            }
    }

    std::vector<Bucket> buckets;
    std::vector<char> black_map_warned(materials.size(), 0);  // once per material, however many draws use it
    ObjBuilder builder(file, attrib, facts, options, textures);
    for (const tinyobj::shape_t& shape : shapes) builder.add_shape(shape, buckets);
    if (buckets.size() > options.max_draws)
        throw InputError(file + ": " + std::to_string(buckets.size()) + " (object, material) pairs; at most " +
                         std::to_string(options.max_draws) + " draws are allowed");
    if (buckets.empty())
        throw InputError(file + (facts.lines_or_points ? ": no faces (only points or lines; lambert draws triangles only)"
                                                       : ": no faces"));

    const std::vector<glm::vec3> smooth = builder.welded_normals();
    for (Bucket& b : buckets) {
        for (const auto& [v, w] : b.smoothed) b.mesh.normals[v] = smooth[w];
        for (const auto& [v, corner] : b.creased) b.mesh.normals[v] = smooth[corner];
        validate_mesh(b.mesh, file + ": object '" + quote_input(b.mesh.name) + "'");
        drop_degenerate(b.mesh.indices, b.mesh.positions);
        if (b.mesh.indices.empty()) continue;
        Draw d;
        d.model = model;
        if (b.texture && b.missing_uv_face > 0) {
            out.warnings.push_back(file + ": object '" + quote_input(b.mesh.name) + "' face " + std::to_string(b.missing_uv_face) +
                                   " has no texture coordinates (vt) for its material's maps; drawn untextured");
            b.texture = nullptr;
            b.mesh.uvs.clear();
            b.mesh.uvs.shrink_to_fit();
        }
        if (b.material >= 0 && static_cast<std::size_t>(b.material) < materials.size()) {
            const tinyobj::material_t& mat = materials[static_cast<std::size_t>(b.material)];
            const auto mi = static_cast<std::size_t>(b.material);
            b.mesh.name += (b.mesh.name.empty() ? "" : "/") + mat.name;
            const bool has_kd = mi < parsed.material_maps.size() && parsed.material_maps[mi].has_kd;
            d.material = mtl_material(mat, file, has_kd, b.texture && b.texture->texture >= 0);
            if (b.texture) {
                d.base_texture = b.texture->texture;
                // The ambient colour follows the diffuse one (Ka absent or 0 0 0), or map_Ka is map_Kd;
                // not where map_Ka is its own texture.
                const bool follows = mat.ambient[0] == 0 && mat.ambient[1] == 0 && mat.ambient[2] == 0;
                d.texture_tints_ambient = (follows || b.texture->ambient_map) && b.texture->ambient < 0;
                d.emission_texture = b.texture->emission;
                d.specular_texture = b.texture->specular;
                d.ambient_texture = b.texture->ambient;
                if (mi < parsed.material_maps.size() && !black_map_warned[mi]) {
                    black_map_warned[mi] = 1;
                    warn_black_maps(parsed.material_maps[mi], d, out.warnings);
                }
            }
        }
        if (material) d.material = *material;
        if (b.mesh.name.empty()) b.mesh.name = std::filesystem::path(file).stem().string();
        d.mesh = static_cast<uint32_t>(out.meshes.size());
        out.meshes.push_back(std::move(b.mesh));
        out.draws.push_back(d);
    }
}

}  // namespace lambert
