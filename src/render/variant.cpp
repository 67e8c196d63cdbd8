#include "render/variant.hpp"

#include <iterator>

#include "render/gpu_interface.hpp"

namespace lambert {

const VariantInfo& info(Variant v) {
    static const VariantInfo table[] = {
        {"ambient", "ambient_vert", "ambient_frag", false, LAMBERT_PC_SIZE_NO_NORMAL},
        {"rigid", "rigid_vert", "diffuse_frag", true, LAMBERT_PC_SIZE_NO_NORMAL},
        {"full", "full_vert", "diffuse_frag", true, LAMBERT_PC_SIZE_FULL},
        {"float_inverse", "full_vert", "diffuse_frag", true, LAMBERT_PC_SIZE_FULL,
         NormalMatrixSource::FloatInverseTranspose},
        {"shader_inverse", "shader_inverse_vert", "diffuse_frag", true, LAMBERT_PC_SIZE_NO_NORMAL},
        {"gouraud", "gouraud_vert", "gouraud_frag", true, LAMBERT_PC_SIZE_FULL},
    };
    static_assert(std::size(table) == std::size(kAllVariants));
    return table[static_cast<int>(v)];
}

std::optional<Variant> parse_variant(std::string_view name) {
    for (Variant v : kAllVariants)
        if (name == info(v).name) return v;
    return std::nullopt;
}

VariantChoice choose_variant(const DrawList& list) {
    if (!list.features.diffuse)
        return {Variant::Ambient, "no light with non-zero diffuse: ambient only, no normals needed"};
    if (!list.features.general_transform)
        return {Variant::Rigid, "every transform is rigid or uniformly scaled: mat3(model) + renormalize is exact"};
    return {Variant::Full, "a transform has non-uniform scale, shear or is singular: normal matrix needed"};
}

}  // namespace lambert
