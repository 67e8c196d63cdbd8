// The text half of the OBJ importer (scene/obj_import.hpp): OBJ text to tinyobjloader's
// attributes, shapes and materials. Two parsers give the same result:
//  - parse_obj_reference: the text checked and rewritten line by line (prepare_text), then
//    tinyobjloader's LoadObj. It handles every input, and it is the one that reports errors.
//  - parse_obj_fast: one pass over the text (on two threads for large ones), no copy of it, for
//    the statements real files use (v, vn, vt, f, s, o, g, usemtl, mtllib, comments). It
//    declines (nullopt) any line whose meaning it does not reproduce exactly — another
//    statement, a number or index in a form outside its grammar, anything the reference would
//    refuse — and the caller then runs the reference on the whole text. Numbers are read with
//    tinyobjloader's own arithmetic, so the floats are bit for bit those of LoadObj
//    (test_obj_parse compares the two on every OBJ file of the repository and on generated ones;
//    fuzz_obj compares them on every input).
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scene/input_files.hpp"
#include "scene/mtl_maps.hpp"
#include "scene/tinyobj.hpp"

namespace lambert {

// What the importer needs to know about the text besides what tinyobjloader reports.
struct ObjFacts {
    bool smoothing_groups = false;  // any `s` statement
    bool lines_or_points = false;   // any `l` or `p` statement
    std::size_t objects = 0;        // objects and groups (`o`, `g`) with faces: each is a draw at least
};

struct ObjText {
    tinyobj::attrib_t attrib;  // vertices, normals, texcoords (u, v) (the fast parser leaves colours empty)
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::vector<MtlMaps> material_maps;  // per material: its texture maps (scene/mtl_maps.hpp)
    ObjFacts facts;
};

// True when `w` starts like a number and has an exponent of more than 9 digits: tinyobjloader's
// number parser overflows an int on those ("1e-2147483648": undefined behaviour, found by
// fuzz_obj), so such a word is refused before it reaches the parser.
bool huge_exponent(std::string_view w);

// Reads `mtllib` files beneath the OBJ file's folder, through InputFiles. A missing one is not
// an error: the faces that use its materials get the default colour. One that resolves outside
// the folder, is not a regular file or is too large is an InputError, as is a number that
// tinyobjloader cannot read safely (huge_exponent), named by the .mtl file and line. A file
// named twice (under any spelling) is parsed once. Each material's texture maps go to `maps`, at
// the material's index (scan_mtl_maps).
class MtlReader : public tinyobj::MaterialReader {
public:
    MtlReader(InputFiles& files, const InputFile& obj, std::vector<MtlMaps>& maps) : files_(files), obj_(obj), maps_(maps) {}
    bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* names, std::string* warn, std::string* err) override;

private:
    InputFiles& files_;
    const InputFile& obj_;
    std::vector<MtlMaps>& maps_;
    std::set<std::pair<uint64_t, uint64_t>> parsed_;
};

// Throws InputError("<file>: line N: ...") for what prepare_text refuses, for more objects with
// faces than `max_draws` (before tinyobjloader builds a shape per object) and for what LoadObj
// reports as an error.
ObjText parse_obj_reference(std::string_view text, const std::string& file, InputFiles& files,
                            const InputFile& obj, std::size_t max_draws);

// nullopt when the text has a line it does not handle (see above), or more objects with faces
// than `max_draws`, or when reading an mtllib file throws: the reference then decides.
// Texts of kObjSplitBytes and more are read on two threads, split in the middle at a line end.
std::optional<ObjText> parse_obj_fast(std::string_view text, InputFiles& files, const InputFile& obj,
                                      std::size_t max_draws);
inline constexpr std::size_t kObjSplitBytes = std::size_t{1} << 18;

// The same with the split chosen: after the first line end at or after byte `split_from` (none
// there: one thread). The second thread reads from there the v, vn, vt and f lines (their
// numbers continue those of the first part, counted beforehand) up to the first other statement,
// where the first thread, done with its part, goes on. The result is the same wherever the split
// is (test_obj_parse, fuzz_obj compare them).
std::optional<ObjText> parse_obj_fast(std::string_view text, InputFiles& files, const InputFile& obj,
                                      std::size_t max_draws, std::size_t split_from);

}  // namespace lambert

namespace lambert {

// "" when the two parses agree in everything import_obj reads (vertices and normals bit for bit,
// shapes: names, corners, face sizes, materials and smoothing groups; materials by name;
// ObjFacts), else what differs first. For test_obj_parse and fuzz_obj.
std::string obj_text_difference(const ObjText& a, const ObjText& b);

}  // namespace lambert
