#include "render/variant.hpp"

#include <iterator>

#include "render/gpu_interface.hpp"

namespace lambert {

const VariantInfo& info(Variant v) {
    static const VariantInfo table[] = {
        {"ambient", LAMBERT_LIGHTING_AMBIENT, LAMBERT_LIGHTING_AMBIENT, false, false, false},
        {"rigid", LAMBERT_LIGHTING_RIGID, LAMBERT_LIGHTING_RIGID, false, true, false},
        {"full", LAMBERT_LIGHTING_FULL, LAMBERT_LIGHTING_RIGID, false, true, true},
        {"float_inverse", LAMBERT_LIGHTING_FULL, LAMBERT_LIGHTING_RIGID, false, true, true,
         NormalMatrixSource::FloatInverseTranspose},
        {"shader_inverse", LAMBERT_LIGHTING_SHADER_INVERSE, LAMBERT_LIGHTING_RIGID, false, true, false},
        {"gouraud", LAMBERT_LIGHTING_FULL, LAMBERT_LIGHTING_FULL, true, true, true},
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
    if (!list.features.diffuse && !list.features.specular)
        return {Variant::Ambient, "no diffuse or specular light reaches a surface: no normals needed"};
    if (!list.features.general_transform)
        return {Variant::Rigid, "every transform is rigid or uniformly scaled: mat3(model) + renormalize is exact"};
    return {Variant::Full, "a transform has non-uniform scale, shear or is singular: normal matrix needed"};
}

}  // namespace lambert
