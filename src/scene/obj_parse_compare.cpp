// obj_text_difference (scene/obj_parse.hpp).
#include <cstring>

#include "scene/obj_parse.hpp"

namespace lambert {
namespace {

bool same_floats(const std::vector<tinyobj::real_t>& a, const std::vector<tinyobj::real_t>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0);
}

}  // namespace

std::string obj_text_difference(const ObjText& a, const ObjText& b) {
    if (!same_floats(a.attrib.vertices, b.attrib.vertices)) return "vertices";
    if (!same_floats(a.attrib.normals, b.attrib.normals)) return "normals";
    if (!same_floats(a.attrib.texcoords, b.attrib.texcoords)) return "texcoords";
    if (a.facts.smoothing_groups != b.facts.smoothing_groups || a.facts.lines_or_points != b.facts.lines_or_points ||
        a.facts.objects != b.facts.objects)
        return "facts";
    if (a.materials.size() != b.materials.size()) return "material count";
    for (std::size_t i = 0; i < a.materials.size(); ++i)
        if (a.materials[i].name != b.materials[i].name) return "material " + std::to_string(i);
    if (a.material_maps.size() != b.material_maps.size()) return "material maps count";
    for (std::size_t i = 0; i < a.material_maps.size(); ++i) {
        MtlMaps x = a.material_maps[i], y = b.material_maps[i];  // the .mtl by name: the parses may use two InputFiles
        x.mtl = y.mtl = nullptr;
        if (x != y) return "material maps " + std::to_string(i);
    }
    if (a.shapes.size() != b.shapes.size())
        return "shape count " + std::to_string(a.shapes.size()) + " vs " + std::to_string(b.shapes.size());
    for (std::size_t s = 0; s < a.shapes.size(); ++s) {
        const tinyobj::shape_t &x = a.shapes[s], &y = b.shapes[s];
        const std::string where = "shape " + std::to_string(s) + ": ";
        if (x.name != y.name) return where + "name '" + x.name + "' vs '" + y.name + "'";
        if (x.mesh.num_face_vertices != y.mesh.num_face_vertices) return where + "face sizes";
        if (x.mesh.material_ids != y.mesh.material_ids) return where + "material ids";
        if (x.mesh.smoothing_group_ids != y.mesh.smoothing_group_ids) return where + "smoothing groups";
        if (x.mesh.indices.size() != y.mesh.indices.size()) return where + "corner count";
        for (std::size_t i = 0; i < x.mesh.indices.size(); ++i) {
            const tinyobj::index_t &p = x.mesh.indices[i], &q = y.mesh.indices[i];
            if (p.vertex_index != q.vertex_index || p.normal_index != q.normal_index ||
                p.texcoord_index != q.texcoord_index)
                return where + "corner " + std::to_string(i);
        }
    }
    return "";
}

}  // namespace lambert
