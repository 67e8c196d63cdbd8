// OBJ import. tinyobjloader parses the text (with triangulation off, so every polygon arrives
// whole); this file checks every index, triangulates by ear clipping and computes normals.
#include "scene/obj_import.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <glm/geometric.hpp>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#include <tiny_obj_loader.h>
#pragma GCC diagnostic pop

#include "scene/input_error.hpp"
#include "scene/mesh_tools.hpp"
#include "scene/model_import.hpp"

namespace lambert {

namespace {

// True when `w` starts like a number and has an exponent of more than 9 digits: tinyobjloader's
// number parser overflows an int on those ("1e-2147483648": undefined behaviour, found by
// fuzz_obj), so such a word is refused before it reaches the parser.
bool huge_exponent(const std::string& w) {
    if (w.empty() || !(std::isdigit(static_cast<unsigned char>(w[0])) || w[0] == '+' || w[0] == '-' || w[0] == '.'))
        return false;
    for (std::size_t e = w.find_first_of("eE"); e != std::string::npos; e = w.find_first_of("eE", e + 1)) {
        const std::size_t from = e + 1 < w.size() && (w[e + 1] == '+' || w[e + 1] == '-') ? e + 2 : e + 1;
        if (std::min(w.find_first_not_of("0123456789", from), w.size()) - from > 9) return true;
    }
    return false;
}

// Reads `mtllib` files beneath the OBJ file's folder, through InputFiles. A missing one is not
// an error: the faces that use its materials get the default colour. One that resolves outside
// the folder, is not a regular file or is too large is an InputError, as is a number that
// tinyobjloader cannot read safely (huge_exponent), named by the .mtl file and line. A file
// named twice (under any spelling) is parsed once.
class MtlReader : public tinyobj::MaterialReader {
public:
    MtlReader(InputFiles& files, const InputFile& obj) : files_(files), obj_(obj) {}
    bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* names, std::string* warn, std::string* err) override {
        if (name.empty()) return false;  // "mtllib " with nothing after it: no file, as before
        const InputFile* mtl = files_.open_reference_if_present(obj_, name, "mtllib", kMaxMtlBytes);
        if (!mtl) return false;
        if (!parsed_.insert(mtl->id).second) return true;  // its materials are there already
        const std::string& text = *mtl->bytes;
        std::string word;
        uint32_t n = 1;
        for (std::size_t at = 0; at < text.size(); ++n) {
            const std::size_t end = std::min(text.find('\n', at), text.size());
            std::istringstream words(text.substr(at, end - at));
            for (bool head = true; words >> word && word[0] != '#'; head = false)
                if (!head && huge_exponent(word))
                    throw InputError(mtl->name + ": line " + std::to_string(n) + ": '" + quote_input(word) +
                                     "' has an exponent of more than 9 digits");
            at = end + 1;
        }
        std::istringstream in(text);
        tinyobj::LoadMtl(names, materials, &in, warn, err);
        return true;
    }

private:
    InputFiles& files_;
    const InputFile& obj_;
    std::set<std::pair<uint64_t, uint64_t>> parsed_;
};

// What the importer needs to know about the text besides what tinyobjloader reports.
struct TextFacts {
    bool smoothing_groups = false;  // any `s` statement
    bool lines_or_points = false;   // any `l` or `p` statement
    std::size_t objects = 0;        // objects and groups (`o`, `g`) with faces: each is a draw at least
};

// An optional sign and decimal digits whose value fits an int.
bool is_int(const std::string& s) {
    const std::size_t sign = s.find_first_not_of("+-") == 1 ? 1 : 0;  // length of one leading sign
    if (s.size() == sign || s.size() - sign > 10 || s.find_first_not_of("0123456789", sign) != std::string::npos)
        return false;
    const long long v = std::strtoll(s.c_str(), nullptr, 10);
    return v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max();
}

// Rewrites the text for tinyobjloader and checks what it would get silently wrong, with the
// line number: line ends become \n (tinyobjloader also ends lines at a lone \r); empty trailing
// face slots ("1//", "1/2/") are dropped, since it reads them as the invalid index 0; `v`/`vn`
// numbers must be finite (it turns "nan" into 0); a face may have at most 255 vertices (it
// counts them in a byte).
TextFacts prepare_text(std::string_view in, std::string& out, const std::string& file) {
    TextFacts facts;
    out.clear();
    out.reserve(in.size() + 1);
    std::vector<std::string> words;
    bool faces_since_group = false;
    uint32_t line = 0;
    for (std::size_t at = 0; at < in.size();) {
        ++line;
        std::size_t end = in.find_first_of("\r\n", at);
        if (end == std::string::npos) end = in.size();
        const std::size_t next = in.compare(end, 2, "\r\n") == 0 ? end + 2 : end + 1;
        words.clear();
        for (std::size_t k = at; k < end;) {
            while (k < end && (in[k] == ' ' || in[k] == '\t')) ++k;
            const std::size_t w = k;
            while (k < end && in[k] != ' ' && in[k] != '\t') ++k;
            if (k > w && in[w] == '#') break;  // a comment runs to the end of the line
            if (k > w) words.emplace_back(in, w, k - w);
        }
        const std::string head = words.empty() ? std::string() : words[0];
        const auto where = [&] { return file + ": line " + std::to_string(line) + ": "; };
        for (std::size_t i = 1; i < words.size(); ++i)
            if (huge_exponent(words[i])) throw InputError(where() + "'" + quote_input(words[i]) + "' has an exponent of more than 9 digits");
        if (head == "v" || head == "vn") {
            for (std::size_t i = 1; i < words.size() && i <= 3; ++i) {
                char* stop = nullptr;
                const double x = std::strtod(words[i].c_str(), &stop);
                if (stop == words[i].c_str()) throw InputError(where() + "'" + quote_input(words[i]) + "' is not a number");
                if (!std::isfinite(x) || std::abs(x) > std::numeric_limits<float>::max())
                    throw InputError(where() + "'" + quote_input(words[i]) + "' is not a finite number");
            }
        } else if (head == "s") {
            facts.smoothing_groups = true;
        } else if (head == "o" || head == "g") {
            if (faces_since_group) ++facts.objects;  // tinyobjloader starts a shape here
            faces_since_group = false;
        } else if (head == "l" || head == "p") {
            facts.lines_or_points = true;
        } else if (head == "f") {
            if (words.size() - 1 > 255)
                throw InputError(where() + "a face with " + std::to_string(words.size() - 1) +
                                 " vertices; at most 255 are supported");
            faces_since_group = true;
            out += 'f';
            for (std::size_t i = 1; i < words.size(); ++i) {
                std::string& w = words[i];
                while (!w.empty() && w.back() == '/') w.pop_back();
                // tinyobjloader reads indices with atoi, which turns "99999999999" into -1 (the
                // last vertex) and "2x" into 2: each part must be an integer that fits an int.
                for (std::size_t p = 0; p <= w.size();) {
                    const std::size_t slash = std::min(w.find('/', p), w.size());
                    const std::string part = w.substr(p, slash - p);
                    if (!part.empty() && !is_int(part))
                        throw InputError(where() + "face index '" + quote_input(part) + "' is not an integer in the range of int");
                    p = slash + 1;
                }
                out += ' ';
                out += w;
            }
            out += '\n';
            at = next;
            continue;
        }
        out.append(in, at, end - at);
        out += '\n';
        at = next;
    }
    if (faces_since_group) ++facts.objects;
    return facts;
}

// One output mesh being filled: one (shape, material) pair.
struct Bucket {
    Mesh mesh;
    int material = -1;
    std::unordered_map<uint64_t, uint32_t> vertex_of;  // dedup key -> vertex in mesh
    std::vector<int64_t> smooth_key;                   // per vertex: welded smooth vertex, or -1
    std::vector<std::pair<uint32_t, std::size_t>> creased;  // (vertex, corner of the welded triangles)
};

class ObjBuilder {
public:
    ObjBuilder(const std::string& file, const tinyobj::attrib_t& attrib, const TextFacts& facts, const ImportOptions& o)
        : file_(file), a_(attrib), facts_(facts), flat_(o.obj_flat_normals), crease_(o.obj_smooth_angle) {}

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
    uint32_t emit(Bucket& b, const tinyobj::index_t& idx, uint64_t key, int64_t smooth, const glm::vec3& normal);

    const std::string& file_;
    const tinyobj::attrib_t& a_;
    const TextFacts& facts_;
    bool flat_;
    std::optional<double> crease_;  // auto-smooth: one welded vertex per position, normals per corner
    std::unordered_map<uint64_t, uint32_t> weld_of_;  // (vertex, smoothing group) -> welded vertex
    std::vector<glm::vec3> weld_pos_;
    std::vector<uint32_t> weld_tris_;  // triangles of the smooth faces, in welded vertices
};

// The bucket's vertex for `key` (new if unseen, or always new with key == 0).
uint32_t ObjBuilder::emit(Bucket& b, const tinyobj::index_t& idx, uint64_t key, int64_t smooth, const glm::vec3& normal) {
    if (key != 0)
        if (const auto it = b.vertex_of.find(key); it != b.vertex_of.end()) return it->second;
    const auto v = static_cast<uint32_t>(b.mesh.positions.size());
    b.mesh.positions.push_back(position(idx.vertex_index));
    b.mesh.normals.push_back(normal);
    b.smooth_key.push_back(smooth);
    if (key != 0) b.vertex_of.emplace(key, v);
    return v;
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

    std::size_t first = 0;
    for (std::size_t f = 0; f < m.num_face_vertices.size(); first += m.num_face_vertices[f], ++f) {
        const std::size_t count = m.num_face_vertices[f];
        if (count < 3) continue;  // tinyobjloader already drops these with a warning
        const tinyobj::index_t* face = m.indices.data() + first;
        bool has_normals = true;
        std::vector<glm::dvec3> polygon;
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
            out.push_back(std::move(b));
        }
        Bucket& b = out[slot->second];
        // Computed normals: smooth within the face's smoothing group, flat for `s off`/`s 0` faces
        // and for every face of a file without `s`; flat everywhere with the flat option; with a
        // crease angle, one group for the whole file, normals per corner.
        const unsigned group = crease_ ? 1u : facts_.smoothing_groups ? m.smoothing_group_ids[f] : 0u;
        const bool flat = !has_normals && (flat_ || group == 0);
        const std::vector<uint32_t> tris = triangulate_polygon(polygon);
        for (std::size_t t = 0; t < tris.size(); t += 3) {
            const tinyobj::index_t* c[3] = {&face[tris[t]], &face[tris[t + 1]], &face[tris[t + 2]]};
            glm::vec3 face_normal(0, 0, 1);
            if (flat) {
                const glm::dvec3 n = area_normal(polygon[tris[t]], polygon[tris[t + 1]], polygon[tris[t + 2]]);
                if (glm::length(n) > 0.0) face_normal = glm::vec3(glm::normalize(n));
            }
            uint32_t welded[3] = {0, 0, 0};
            for (int k = 0; k < 3; ++k) {
                const tinyobj::index_t& idx = *c[k];
                const auto v = static_cast<uint64_t>(idx.vertex_index);
                if (has_normals) {
                    const auto ni = static_cast<std::size_t>(idx.normal_index) * 3;
                    const glm::vec3 n(a_.normals[ni], a_.normals[ni + 1], a_.normals[ni + 2]);
                    // Key: vertex and normal index (+1 so that no key is 0), top bit clear.
                    b.mesh.indices.push_back(emit(b, idx, ((v << 31) | static_cast<uint64_t>(idx.normal_index)) + 1, -1, n));
                } else if (flat) {
                    b.mesh.indices.push_back(emit(b, idx, 0, -1, face_normal));
                } else {
                    const uint64_t wkey = (v << 32) | group;
                    auto [w, fresh] = weld_of_.try_emplace(wkey, static_cast<uint32_t>(weld_pos_.size()));
                    if (fresh) weld_pos_.push_back(position(idx.vertex_index));
                    welded[k] = w->second;
                    if (crease_) {  // a vertex of its own, its normal that of its corner
                        b.creased.emplace_back(emit(b, idx, 0, -1, glm::vec3(0, 0, 1)), weld_tris_.size() + std::size_t(k));
                        b.mesh.indices.push_back(b.creased.back().first);
                    } else {
                        b.mesh.indices.push_back(emit(b, idx, (uint64_t{1} << 63) | w->second, w->second, glm::vec3(0, 0, 1)));
                    }
                }
            }
            if (!has_normals && !flat) weld_tris_.insert(weld_tris_.end(), welded, welded + 3);
        }
    }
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
Material mtl_material(const tinyobj::material_t& mat, const std::string& file) {
    Material m;
    const bool textured_only = mat.diffuse[0] == 0 && mat.diffuse[1] == 0 && mat.diffuse[2] == 0 &&
                               !mat.diffuse_texname.empty();
    if (!textured_only) m.diffuse = mtl_colour(mat.diffuse, "Kd", 1.0, mat, file);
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
    std::string prepared;
    const TextFacts facts = prepare_text(text, prepared, file);
    // Refused before tinyobjloader builds a shape per object (10^6 one-face objects would
    // otherwise take gigabytes before any check).
    if (facts.objects > options.max_draws)
        throw InputError(file + ": " + std::to_string(facts.objects) + " objects or groups with faces; at most " +
                         std::to_string(options.max_draws) + " draws are allowed");

    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    std::istringstream in(prepared);
    MtlReader mtl(files, obj);
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, &mtl, /*triangulate=*/false,
                          /*default_vcols_fallback=*/false))
        throw InputError(file + ": " + one_line(err, "tinyobjloader reported an unspecified error"));

    // prepare_text checked the numbers already; this guards against parser surprises.
    for (std::size_t i = 0; i < attrib.vertices.size(); ++i)
        if (!std::isfinite(attrib.vertices[i]))
            throw InputError(file + ": vertex " + std::to_string(i / 3 + 1) + " is not finite (NaN or infinity)");
    for (std::size_t i = 0; i < attrib.normals.size(); ++i)
        if (!std::isfinite(attrib.normals[i]))
            throw InputError(file + ": normal " + std::to_string(i / 3 + 1) + " is not finite (NaN or infinity)");

    std::vector<Bucket> buckets;
    ObjBuilder builder(file, attrib, facts, options);
    for (const tinyobj::shape_t& shape : shapes) builder.add_shape(shape, buckets);
    if (buckets.size() > options.max_draws)
        throw InputError(file + ": " + std::to_string(buckets.size()) + " (object, material) pairs; at most " +
                         std::to_string(options.max_draws) + " draws are allowed");
    if (buckets.empty())
        throw InputError(file + (facts.lines_or_points ? ": no faces (only points or lines; lambert draws triangles only)"
                                                       : ": no faces"));

    const std::vector<glm::vec3> smooth = builder.welded_normals();
    for (Bucket& b : buckets) {
        for (std::size_t v = 0; v < b.mesh.positions.size(); ++v)
            if (b.smooth_key[v] >= 0) b.mesh.normals[v] = smooth[static_cast<std::size_t>(b.smooth_key[v])];
        for (const auto& [v, corner] : b.creased) b.mesh.normals[v] = smooth[corner];
        validate_mesh(b.mesh, file + ": object '" + quote_input(b.mesh.name) + "'");
        drop_degenerate(b.mesh.indices, b.mesh.positions);
        if (b.mesh.indices.empty()) continue;
        Draw d;
        d.model = model;
        if (b.material >= 0 && static_cast<std::size_t>(b.material) < materials.size()) {
            const tinyobj::material_t& mat = materials[static_cast<std::size_t>(b.material)];
            b.mesh.name += (b.mesh.name.empty() ? "" : "/") + mat.name;
            d.material = mtl_material(mat, file);
        }
        if (material) d.material = *material;
        if (b.mesh.name.empty()) b.mesh.name = std::filesystem::path(file).stem().string();
        d.mesh = static_cast<uint32_t>(out.meshes.size());
        out.meshes.push_back(std::move(b.mesh));
        out.draws.push_back(d);
    }
}

}  // namespace lambert
