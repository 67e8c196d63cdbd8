#include "scene/draw_list.hpp"

namespace lambert {

DrawList prepare_draws(const Scene& scene) {
    DrawList list;
    for (const Light& l : scene.lighting.lights)
        if (l.diffuse.r > 0.0 || l.diffuse.g > 0.0 || l.diffuse.b > 0.0) list.features.diffuse = true;
    list.draws.reserve(scene.draws.size());
    for (const Draw& d : scene.draws) {
        PreparedDraw p{d, normal_matrix(glm::dmat3(d.model))};
        if (p.normal.cls == TransformClass::General || p.normal.cls == TransformClass::Singular)
            list.features.general_transform = true;
        if (p.normal.mirrored) list.features.mirrored = true;
        list.draws.push_back(p);
    }
    return list;
}

}  // namespace lambert
