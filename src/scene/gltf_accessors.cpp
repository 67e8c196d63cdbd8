// GltfAccessors (scene/gltf_accessors.hpp).
#include "scene/gltf_accessors.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "io/huge_pages.hpp"
#include "scene/input_error.hpp"

namespace lambert {
namespace {

bool fits(std::size_t offset, std::size_t length, std::size_t size) { return offset <= size && length <= size - offset; }

// One component of type `ct` at p, as a double (normalized integers mapped to [0, 1]/[-1, 1]).
double component(const unsigned char* p, int ct, bool normalized) {
    switch (ct) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: { int8_t v; std::memcpy(&v, p, 1); return normalized ? std::max(v / 127.0, -1.0) : v; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: { uint8_t v; std::memcpy(&v, p, 1); return normalized ? v / 255.0 : v; }
        case TINYGLTF_COMPONENT_TYPE_SHORT: { int16_t v; std::memcpy(&v, p, 2); return normalized ? std::max(v / 32767.0, -1.0) : v; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p, 2); return normalized ? v / 65535.0 : v; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t v; std::memcpy(&v, p, 4); return v; }
        default: { float v; std::memcpy(&v, p, 4); return v; }  // FLOAT (the only other type let through)
    }
}

std::size_t component_size(int ct) {
    switch (ct) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;  // INT and DOUBLE are not glTF 2.0 accessor types
    }
}

const char* type_name(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return "SCALAR";
        case TINYGLTF_TYPE_VEC2: return "VEC2";
        case TINYGLTF_TYPE_VEC3: return "VEC3";
        default: return "VEC4";
    }
}

std::string accessor_context(int index, const std::string& role) { return "accessor " + std::to_string(index) + " (" + role + ")"; }

// The unsigned integer at p of `size` bytes (1, 2 or 4).
template <typename T>
void widen(const unsigned char* p, std::size_t stride, std::size_t count, uint32_t* out) {
    for (std::size_t i = 0; i < count; ++i) {
        T v;
        std::memcpy(&v, p + i * stride, sizeof v);
        out[i] = v;
    }
}

}  // namespace

void GltfAccessors::fail(const std::string& what) const { throw InputError(file_ + ": " + what); }

// Start of `count` elements of `elem` bytes at `offset` in buffer view `view`, all inside the
// view and the view inside its buffer. `stride` in: 0 = use the view's byteStride (or packed).
const unsigned char* GltfAccessors::view_bytes(int view, std::size_t offset, std::size_t count, std::size_t elem,
                                               std::size_t& stride, const std::string& ctx) const {
    if (view < 0 || static_cast<std::size_t>(view) >= m_.bufferViews.size())
        fail(ctx + ": bufferView " + std::to_string(view) + " does not exist");
    const tinygltf::BufferView& bv = m_.bufferViews[static_cast<std::size_t>(view)];
    const std::string vctx = ctx + ": bufferView " + std::to_string(view);
    if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= m_.buffers.size())
        fail(vctx + ": buffer " + std::to_string(bv.buffer) + " does not exist");
    const std::vector<unsigned char>& data = m_.buffers[static_cast<std::size_t>(bv.buffer)].data;
    if (!fits(bv.byteOffset, bv.byteLength, data.size()))
        fail(vctx + ": byteOffset " + std::to_string(bv.byteOffset) + " + byteLength " + std::to_string(bv.byteLength) +
             " exceeds the " + std::to_string(data.size()) + " bytes of buffer " + std::to_string(bv.buffer));
    if (stride == 0) stride = bv.byteStride == 0 ? elem : bv.byteStride;
    if (stride < elem || stride > 252)
        fail(vctx + ": byteStride " + std::to_string(stride) + " is not in " + std::to_string(elem) + "..252 bytes");
    if (count > 0) {
        // count < 2^32 (capped by the caller) and stride <= 252: no overflow.
        const std::size_t span = (count - 1) * stride + elem;
        if (!fits(offset, span, bv.byteLength))
            fail(ctx + ": byteOffset " + std::to_string(offset) + " + " + std::to_string(count) + " elements (" +
                 std::to_string(span) + " bytes) exceeds the byteLength " + std::to_string(bv.byteLength) +
                 " of bufferView " + std::to_string(view));
    }
    return data.data() + bv.byteOffset + offset;
}

// The checks that come before any read: the accessor exists, has a glTF component type, the
// element type wanted, and normalization only where the spec allows it.
const tinygltf::Accessor& GltfAccessors::checked(int index, int type, const std::string& ctx) const {
    if (index < 0 || static_cast<std::size_t>(index) >= m_.accessors.size()) fail(ctx + " does not exist");
    const tinygltf::Accessor& a = m_.accessors[static_cast<std::size_t>(index)];
    if (component_size(a.componentType) == 0) fail(ctx + ": componentType " + std::to_string(a.componentType) + " is not valid");
    if (a.type != type)
        fail(ctx + ": type must be " + type_name(type) + ", got code " + std::to_string(a.type));
    if (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
        fail(ctx + ": normalized is not allowed for this componentType");
    return a;
}

// Every read counts against the file's component budget, a cached one too: each primitive that
// reads an accessor copies its values into a mesh of its own.
void GltfAccessors::charge(const tinygltf::Accessor& a, std::size_t ncomp, const std::string& ctx) {
    components_read_ += a.count * ncomp;  // count < 2^32 (checked before the first read): no overflow
    if (components_read_ > kMaxComponentsPerFile)
        fail(ctx + ": the file's primitives read more than " + std::to_string(kMaxComponentsPerFile) +
             " accessor components in total");
}

// The checks of a read that decodes: the count cap, the unbacked budget, the buffer bounds (a
// count that the file's bytes cannot back, e.g. "count": 4000000000 on a small buffer, is refused
// before anything of that size is allocated), then the charge. The first element's bytes, or
// nullptr without a bufferView.
const unsigned char* GltfAccessors::first_read(const tinygltf::Accessor& a, std::size_t elem, std::size_t ncomp,
                                               std::size_t& stride, const std::string& ctx) {
    // A buffer-backed count is bounded by the buffer below; unbacked ones (zeros + sparse) by this cap.
    if (a.count > std::size_t{std::numeric_limits<uint32_t>::max()}) fail(ctx + ": count " + std::to_string(a.count) + " is too large");
    if (a.bufferView < 0 && (unbacked_read_ += a.count) > kMaxUnbackedElementsPerFile)
        fail(ctx + ": count " + std::to_string(a.count) + " without a bufferView: the file's accessors without one hold more than " +
             std::to_string(kMaxUnbackedElementsPerFile) + " elements in total");
    stride = 0;
    const unsigned char* p = a.bufferView >= 0 ? view_bytes(a.bufferView, a.byteOffset, a.count, elem, stride, ctx) : nullptr;
    charge(a, ncomp, ctx);
    return p;
}

const std::vector<double>& GltfAccessors::values(int index, const std::string& role, int type) {
    const std::string ctx = accessor_context(index, role);
    const tinygltf::Accessor& a = checked(index, type, ctx);
    const std::size_t csize = component_size(a.componentType);
    const std::size_t ncomp = static_cast<std::size_t>(tinygltf::GetNumComponentsInType(static_cast<uint32_t>(type)));
    const std::size_t elem = csize * ncomp;
    if (const auto hit = decoded_.find(index); hit != decoded_.end()) {  // checked above
        charge(a, ncomp, ctx);
        return hit->second;
    }
    std::size_t stride = 0;
    const unsigned char* p = first_read(a, elem, ncomp, stride, ctx);
    std::vector<double> values(a.count * ncomp, 0.0);  // spec: no bufferView means zeros
    if (a.bufferView >= 0) {
        for (std::size_t i = 0; i < a.count; ++i)
            for (std::size_t c = 0; c < ncomp; ++c) values[i * ncomp + c] = component(p + i * stride + c * csize, a.componentType, a.normalized);
    }
    if (a.sparse.isSparse) {  // tinygltf parses sparse accessors but does not apply them
        const auto& s = a.sparse;
        const std::string sctx = ctx + ": sparse";
        if (s.count < 1 || static_cast<std::size_t>(s.count) > a.count)
            fail(sctx + " count " + std::to_string(s.count) + " is not in 1.." + std::to_string(a.count));
        const int ict = s.indices.componentType;
        if (ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT && ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            fail(sctx + " indices componentType " + std::to_string(ict) + " is not an unsigned integer type");
        if (s.indices.byteOffset < 0 || s.values.byteOffset < 0) fail(sctx + " byteOffset is negative");
        const std::size_t n = static_cast<std::size_t>(s.count), isize = component_size(ict);
        std::size_t istride = isize, vstride = elem;  // sparse data is tightly packed
        const unsigned char* ip = view_bytes(s.indices.bufferView, static_cast<std::size_t>(s.indices.byteOffset), n, isize, istride, sctx + " indices");
        const unsigned char* vp = view_bytes(s.values.bufferView, static_cast<std::size_t>(s.values.byteOffset), n, elem, vstride, sctx + " values");
        for (std::size_t k = 0; k < n; ++k) {
            const double target = component(ip + k * isize, ict, false);
            if (!(target < static_cast<double>(a.count)))
                fail(sctx + " index " + std::to_string(k) + " is out of range for count " + std::to_string(a.count));
            // (the value itself is not quoted: it comes from a buffer, whose bytes stay private)
            const std::size_t t = static_cast<std::size_t>(target);
            for (std::size_t c = 0; c < ncomp; ++c) values[t * ncomp + c] = component(vp + k * elem + c * csize, a.componentType, a.normalized);
        }
    }
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!std::isfinite(values[i]) || std::abs(values[i]) > std::numeric_limits<float>::max())
            fail(ctx + ": element " + std::to_string(i / ncomp) + " component " + std::to_string(i % ncomp) + " is not finite");
    return decoded_.emplace(index, std::move(values)).first->second;
}

// Not cached: a second read copies from the buffer again, after the same checks (which passed the
// first time) and the same charge that values makes on a cache hit.
std::vector<glm::vec3> GltfAccessors::vec3s(int index, const std::string& role) {
    const std::string ctx = accessor_context(index, role);
    const tinygltf::Accessor& a = checked(index, TINYGLTF_TYPE_VEC3, ctx);
    std::vector<glm::vec3> out;
    if (!direct_ || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || a.bufferView < 0 || a.sparse.isSparse) {
        const std::vector<double>& xyz = values(index, role, TINYGLTF_TYPE_VEC3);
        reserve_huge(out, xyz.size() / 3);
        for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) out.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);
        return out;
    }
    std::size_t stride = 0;
    const unsigned char* p = first_read(a, sizeof(glm::vec3), 3, stride, ctx);
    resize_huge(out, a.count);
    static_assert(sizeof(glm::vec3) == 12);
    if (stride == sizeof(glm::vec3)) {
        if (a.count > 0) std::memcpy(out.data(), p, a.count * sizeof(glm::vec3));
    } else {
        for (std::size_t i = 0; i < a.count; ++i) std::memcpy(&out[i], p + i * stride, sizeof(glm::vec3));
    }
    for (std::size_t i = 0; i < out.size(); ++i)
        for (int c = 0; c < 3; ++c)
            if (!std::isfinite(out[i][c]))  // for a float: the same as values' finite and within float's range
                fail(ctx + ": element " + std::to_string(i) + " component " + std::to_string(c) + " is not finite");
    return out;
}

std::vector<uint32_t> GltfAccessors::indices(int index, const std::string& role) {
    const std::string ctx = accessor_context(index, role);
    const tinygltf::Accessor& a = checked(index, TINYGLTF_TYPE_SCALAR, ctx);
    const int ct = a.componentType;
    const bool unsigned_int = ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                              ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    std::vector<uint32_t> out;
    if (!direct_ || !unsigned_int || a.normalized || a.bufferView < 0 || a.sparse.isSparse) {
        const std::vector<double>& v = values(index, role, TINYGLTF_TYPE_SCALAR);
        reserve_huge(out, v.size());
        for (const double x : v) out.push_back(static_cast<uint32_t>(x));
        return out;
    }
    const std::size_t csize = component_size(ct);
    std::size_t stride = 0;
    const unsigned char* p = first_read(a, csize, 1, stride, ctx);
    resize_huge(out, a.count);
    if (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT && stride == 4) {
        if (a.count > 0) std::memcpy(out.data(), p, a.count * 4);
    } else if (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
        widen<uint32_t>(p, stride, a.count, out.data());
    } else if (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
        widen<uint16_t>(p, stride, a.count, out.data());
    } else {
        widen<uint8_t>(p, stride, a.count, out.data());
    }
    return out;
}

}  // namespace lambert
