#include "scene/draw_list.hpp"

namespace lambert {

DrawList prepare_draws(const Scene& scene) {
    DrawList list;
    const auto any = [](const glm::dvec3& c) { return c.r > 0.0 || c.g > 0.0 || c.b > 0.0; };
    bool light_diffuse = false, light_specular = false, mat_diffuse = false, mat_specular = false;
    for (const Light& l : scene.lighting.lights) {
        light_diffuse = light_diffuse || any(l.diffuse);
        light_specular = light_specular || any(l.specular);
    }
    for (const Draw& d : scene.draws) {
        mat_diffuse = mat_diffuse || any(d.material.diffuse);
        mat_specular = mat_specular || any(d.material.specular);
        if (d.mesh < scene.meshes.size() && !scene.meshes[d.mesh].colors.empty()) list.features.vertex_colors = true;
    }
    list.features.diffuse = light_diffuse && mat_diffuse;
    list.features.specular = light_specular && mat_specular;
    list.draws.reserve(scene.draws.size());
    for (const Draw& d : scene.draws) {
        PreparedDraw p{d, normal_matrix(glm::dmat3(d.model))};
        const bool uvs = d.mesh < scene.meshes.size() && !scene.meshes[d.mesh].uvs.empty();
        const auto usable = [&](int32_t& t, bool colour) {
            if (t < 0 || std::size_t(t) >= scene.textures.size() || !uvs || !colour) t = -1;
            return t >= 0;
        };
        if (usable(p.draw.base_texture, true)) list.features.textures = true;
        if (usable(p.draw.emission_texture, any(d.material.emission))) list.features.emission_maps = true;
        if (usable(p.draw.specular_texture, any(d.material.specular))) list.features.specular_maps = true;
        if (usable(p.draw.ambient_texture, any(d.material.ambient))) list.features.ambient_maps = true;
        if (p.normal.cls == TransformClass::General || p.normal.cls == TransformClass::Singular)
            list.features.general_transform = true;
        if (p.normal.mirrored) list.features.mirrored = true;
        list.draws.push_back(p);
    }
    return list;
}

}  // namespace lambert
