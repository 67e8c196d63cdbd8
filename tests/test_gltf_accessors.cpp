// The direct accessor reads (GltfAccessors::vec3s and indices copying FLOAT VEC3 and unsigned
// SCALAR accessors straight into the mesh's arrays) against the reference through doubles
// (GltfAccessors::values, the same class with `direct` off): on random models (component types,
// element types, strides, offsets, counts beyond the views, missing views and buffers, sparse and
// normalized accessors, NaN and infinity in the bytes) the same sequence of reads gives the same
// values bit for bit, or the same error at the same read; and the component budget ends both at
// the same read. CPU only, no file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "scene/gltf_accessors.hpp"
#include "scene/input_error.hpp"

using namespace lambert;

namespace {

// One read's outcome: its bytes or its error.
struct Outcome {
    std::vector<unsigned char> bytes;
    std::string error;
    bool operator==(const Outcome&) const = default;
};

template <typename T>
Outcome outcome(const std::vector<T>& v) {
    Outcome o;
    o.bytes.resize(v.size() * sizeof(T));
    if (!v.empty()) std::memcpy(o.bytes.data(), v.data(), o.bytes.size());
    return o;
}

Outcome read(GltfAccessors& a, bool vec3, int index) {
    try {
        return vec3 ? outcome(a.vec3s(index, "POSITION")) : outcome(a.indices(index, "indices"));
    } catch (const InputError& e) {
        return Outcome{{}, e.what()};
    }
}

tinygltf::Model random_model(std::mt19937& rng) {
    auto pick = [&](int n) { return int(rng() % unsigned(n)); };
    tinygltf::Model m;
    m.buffers.resize(2);
    for (tinygltf::Buffer& b : m.buffers) {
        b.data.resize(std::size_t(256 + pick(4096)));
        for (unsigned char& c : b.data) c = static_cast<unsigned char>(pick(256));
        // Mostly ordinary floats, some NaN and infinity (bytes 7f c0 / 7f 80 at a float's top).
        for (std::size_t i = 0; i + 4 <= b.data.size(); i += 4) {
            const float f = pick(200) == 0 ? std::numeric_limits<float>::infinity()
                            : pick(200) == 0 ? std::nanf("")
                                             : float(pick(20000) - 10000) / 64.0f;
            if (pick(4) != 0) std::memcpy(&b.data[i], &f, 4);
        }
    }
    for (int v = 0; v < 6; ++v) {
        tinygltf::BufferView bv;
        bv.buffer = pick(10) == 0 ? 5 : pick(2);
        bv.byteOffset = std::size_t(pick(8) == 0 ? pick(5000) : 4 * pick(64));
        bv.byteLength = std::size_t(pick(8) == 0 ? pick(6000) : pick(2000));
        const std::size_t strides[] = {0, 0, 0, 1, 2, 4, 6, 12, 13, 16, 24, 252, 256};
        bv.byteStride = strides[pick(13)];
        m.bufferViews.push_back(bv);
    }
    const int types[] = {TINYGLTF_TYPE_SCALAR, TINYGLTF_TYPE_VEC2, TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4};
    const int components[] = {TINYGLTF_COMPONENT_TYPE_FLOAT,         TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                              TINYGLTF_COMPONENT_TYPE_SHORT,         TINYGLTF_COMPONENT_TYPE_BYTE,
                              TINYGLTF_COMPONENT_TYPE_INT,           TINYGLTF_COMPONENT_TYPE_DOUBLE};
    for (int k = 0; k < 12; ++k) {
        tinygltf::Accessor a;
        a.type = pick(3) == 0 ? types[pick(4)] : pick(2) ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_SCALAR;
        a.componentType = pick(3) == 0 ? components[pick(8)] : components[pick(4)];
        a.normalized = pick(6) == 0;
        a.bufferView = pick(10) == 0 ? -1 : pick(12) == 0 ? 9 : pick(6);
        a.byteOffset = std::size_t(pick(4) == 0 ? pick(64) : 4 * pick(8));
        a.count = std::size_t(pick(20) == 0 ? (std::size_t{1} << 33) : std::size_t(pick(150)));
        if (pick(8) == 0) {
            a.sparse.isSparse = true;
            a.sparse.count = pick(6);
            a.sparse.indices.bufferView = pick(6);
            a.sparse.indices.byteOffset = 4 * pick(8);
            a.sparse.indices.componentType = components[1 + pick(3)];
            a.sparse.values.bufferView = pick(6);
            a.sparse.values.byteOffset = 4 * pick(8);
        }
        m.accessors.push_back(a);
    }
    return m;
}

}  // namespace

TEST(GltfAccessors, DirectReadsAreTheReferenceBitForBit) {
    std::mt19937 rng(20261222);
    std::size_t direct_values = 0, errors = 0;
    for (int model = 0; model < 400; ++model) {
        const tinygltf::Model m = random_model(rng);
        const std::string file = "model.glb";
        GltfAccessors direct(file, m), reference(file, m, /*direct=*/false);
        for (int r = 0; r < 40; ++r) {
            const bool vec3 = rng() % 2 == 0;
            const int index = int(rng() % 14) - 1;  // -1 and 12: accessors that do not exist
            const Outcome a = read(direct, vec3, index), b = read(reference, vec3, index);
            ASSERT_EQ(a.error, b.error) << "model " << model << " read " << r;
            ASSERT_TRUE(a == b) << "model " << model << " read " << r << ": values differ";
            if (a.error.empty() && !a.bytes.empty()) ++direct_values;
            if (!a.error.empty()) ++errors;
        }
    }
    // Both outcomes occur often enough for the comparison to mean something.
    EXPECT_GT(direct_values, 1000u);
    EXPECT_GT(errors, 1000u);
}

// The forms a mesh's attributes take in real files, each read directly: values as written.
TEST(GltfAccessors, PackedStridedAndNarrowForms) {
    tinygltf::Model m;
    m.buffers.resize(1);
    std::vector<unsigned char>& data = m.buffers[0].data;
    const float xyz[6] = {1.5f, -2.0f, 3.25f, 4.0f, 5.0f, -6.5f};
    const uint32_t i32[3] = {7, 0, 4000000000u};
    const uint16_t i16[3] = {65535, 2, 3};
    data.resize(256, 0);
    std::memcpy(&data[0], xyz, 24);                              // packed VEC3
    for (int k = 0; k < 2; ++k) std::memcpy(&data[32 + 16 * k], xyz + 3 * k, 12);  // stride 16
    std::memcpy(&data[96], i32, 12);
    std::memcpy(&data[112], i16, 6);
    data[120] = 200, data[121] = 1;
    auto view = [&](std::size_t offset, std::size_t length, std::size_t stride) {
        tinygltf::BufferView bv;
        bv.buffer = 0, bv.byteOffset = offset, bv.byteLength = length, bv.byteStride = stride;
        m.bufferViews.push_back(bv);
        return int(m.bufferViews.size() - 1);
    };
    auto accessor = [&](int v, int ct, int type, std::size_t count) {
        tinygltf::Accessor a;
        a.bufferView = v, a.componentType = ct, a.type = type, a.count = count;
        m.accessors.push_back(a);
    };
    accessor(view(0, 24, 0), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 2);
    accessor(view(32, 28, 16), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 2);
    accessor(view(96, 12, 0), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, 3);
    accessor(view(112, 6, 0), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, 3);
    accessor(view(120, 2, 0), TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_SCALAR, 2);
    accessor(view(96, 12, 8), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, 2);  // every other one
    const std::string file = "forms.glb";
    GltfAccessors a(file, m);
    for (const int k : {0, 1}) {
        const std::vector<glm::vec3> v = a.vec3s(k, "POSITION");
        ASSERT_EQ(v.size(), 2u);
        EXPECT_EQ(v[0], glm::vec3(1.5f, -2.0f, 3.25f)) << k;
        EXPECT_EQ(v[1], glm::vec3(4.0f, 5.0f, -6.5f)) << k;
    }
    EXPECT_EQ(a.indices(2, "i"), (std::vector<uint32_t>{7, 0, 4000000000u}));
    EXPECT_EQ(a.indices(3, "i"), (std::vector<uint32_t>{65535, 2, 3}));
    EXPECT_EQ(a.indices(4, "i"), (std::vector<uint32_t>{200, 1}));
    EXPECT_EQ(a.indices(5, "i"), (std::vector<uint32_t>{7, 4000000000u}));
}

// Reads of one accessor add up against kMaxComponentsPerFile in both ways (no cache in the direct
// one makes a repeated read free), and the same read is refused.
TEST(GltfAccessors, TheComponentBudgetEndsBothAtTheSameRead) {
    tinygltf::Model m;
    m.buffers.resize(1);
    const std::size_t count = std::size_t{1} << 21;  // 2^21 FLOAT VEC3: the 6th read is over 2^25 components
    m.buffers[0].data.assign(12 * count, 0);
    tinygltf::BufferView bv;
    bv.buffer = 0, bv.byteLength = 12 * count;
    m.bufferViews.push_back(bv);
    tinygltf::Accessor a;
    a.bufferView = 0, a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT, a.type = TINYGLTF_TYPE_VEC3, a.count = count;
    m.accessors.push_back(a);
    const std::string file = "budget.glb";
    GltfAccessors direct(file, m), reference(file, m, /*direct=*/false);
    for (std::size_t r = 1;; ++r) {
        const Outcome x = read(direct, true, 0), y = read(reference, true, 0);
        ASSERT_EQ(x.error, y.error) << "read " << r;
        if (!x.error.empty()) {
            EXPECT_EQ(r, GltfAccessors::kMaxComponentsPerFile / (3 * count) + 1);
            EXPECT_NE(x.error.find("accessor components in total"), std::string::npos) << x.error;
            break;
        }
        ASSERT_TRUE(x == y);
        ASSERT_LT(r, 20u);
    }
}
