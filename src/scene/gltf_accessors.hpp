// Reading glTF accessors for the importer (scene/gltf_import.cpp), with every check tinygltf does
// not make: the accessor's component type, element type and normalization; its count; the bytes
// of its buffer view inside the view and the view inside its buffer; the sparse substitution's
// indices; finite values; and two budgets per file (components read, elements without a
// bufferView), so that a small file cannot make the importer allocate or loop without bound.
//
// Two ways to the same values: `values` decodes any accessor into doubles (normalized integers
// mapped to [0, 1] / [-1, 1], sparse values substituted), once per accessor; `vec3s` and
// `indices` copy FLOAT VEC3 and unsigned-integer SCALAR accessors in a buffer view, without
// sparse substitution or normalization, straight into the mesh's arrays (no doubles), and take
// `values` for every other accessor. Both run the same checks in the same order, charge the same
// budgets and throw the same errors, and the values are the same bit for bit (a float through a
// double and back is itself; an integer below 2^32 too): test_gltf_accessors compares the two.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/tinygltf.hpp"

namespace lambert {

class GltfAccessors {
public:
    // Elements of accessors without a bufferView (zeros plus sparse values), summed over the file:
    // they cost no bytes of the file, so without a tight bound of their own a 12 KB file could ask
    // for tens of millions of zero vertices.
    static constexpr std::size_t kMaxUnbackedElementsPerFile = std::size_t{1} << 20;
    // Components (count x VEC3/SCALAR size) read from accessors, summed over the whole file: a small
    // file can make many primitives read the same large or unbacked accessor, so the per-accessor
    // caps alone do not bound memory and time. 2^25 is e.g. 5 million triangles with normals.
    static constexpr std::size_t kMaxComponentsPerFile = std::size_t{1} << 25;

    // `direct` false: vec3s and indices go through values (the reference for the comparison).
    GltfAccessors(const std::string& file, const tinygltf::Model& model, bool direct = true)
        : file_(file), m_(model), direct_(direct) {}

    // Accessor `index` read for `role` (e.g. "POSITION of mesh 0 primitive 0"), which needs element
    // type `type` (SCALAR, VEC2, VEC3 or VEC4): count * components values with the sparse
    // substitution applied, all finite. Decoded once per accessor however many primitives read it;
    // every read counts against the component budget.
    const std::vector<double>& values(int index, const std::string& role, int type);
    // A VEC3 accessor as float triples (what values gives, converted to float).
    std::vector<glm::vec3> vec3s(int index, const std::string& role);
    // A SCALAR accessor as uint32 (what values gives, converted to uint32).
    std::vector<uint32_t> indices(int index, const std::string& role);

private:
    [[noreturn]] void fail(const std::string& what) const;
    const tinygltf::Accessor& checked(int index, int type, const std::string& ctx) const;
    const unsigned char* first_read(const tinygltf::Accessor& a, std::size_t elem, std::size_t ncomp,
                                    std::size_t& stride, const std::string& ctx);
    void charge(const tinygltf::Accessor& a, std::size_t ncomp, const std::string& ctx);
    const unsigned char* view_bytes(int view, std::size_t offset, std::size_t count, std::size_t elem,
                                    std::size_t& stride, const std::string& ctx) const;

    const std::string& file_;
    const tinygltf::Model& m_;
    bool direct_;
    std::size_t components_read_ = 0;  // against kMaxComponentsPerFile
    std::size_t unbacked_read_ = 0;    // against kMaxUnbackedElementsPerFile
    std::map<int, std::vector<double>> decoded_;  // accessor index -> values
};

}  // namespace lambert
