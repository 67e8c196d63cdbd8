// Which pipeline variant a scene gets: the cheapest one that renders it exactly.
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "render/gpu_interface.hpp"
#include "render/shader_features.hpp"
#include "scene/draw_list.hpp"

namespace lambert {
namespace {

Scene scene_with(std::initializer_list<glm::dmat4> models, bool lit = true, glm::dvec3 diffuse = glm::dvec3(1.0)) {
    Scene s;
    s.meshes.push_back({});
    for (const glm::dmat4& m : models) s.draws.push_back({0, m, Material::colored({0.5, 0.5, 0.5}), false});
    if (lit) s.lighting.lights.push_back(Light::directional({0, 1, 0}, diffuse));
    return s;
}

Variant choice(const Scene& s) { return choose_variant(prepare_draws(s)).variant; }

const glm::dmat4 I(1.0);
glm::dmat4 rot(double a, glm::dvec3 axis) { return glm::rotate(I, a, axis); }
glm::dmat4 scl(glm::dvec3 s) { return glm::scale(I, s); }

TEST(VariantChoice, NoLightOrNoDiffuseIsAmbient) {
    EXPECT_EQ(choice(scene_with({scl({1, 2, 3})}, false)), Variant::Ambient);
    EXPECT_EQ(choice(scene_with({scl({1, 2, 3})}, true, glm::dvec3(0.0))), Variant::Ambient);
}

TEST(VariantChoice, RigidUniformAndMirroredSimilaritiesAreRigid) {
    EXPECT_EQ(choice(scene_with({I})), Variant::Rigid);
    EXPECT_EQ(choice(scene_with({glm::translate(rot(0.3, {1, 0, 0}), glm::dvec3(1e6, 0, 0))})), Variant::Rigid);
    EXPECT_EQ(choice(scene_with({rot(0.3, {1, 1, 0}) * scl(glm::dvec3(7.0))})), Variant::Rigid);
    EXPECT_EQ(choice(scene_with({scl({-2, 2, 2}), rot(2.0, {0, 0, 1})})), Variant::Rigid);
}

TEST(VariantChoice, NonUniformShearOrSingularIsFull) {
    EXPECT_EQ(choice(scene_with({I, scl({1, 1, 1.001})})), Variant::Full);
    glm::dmat4 shear = I;
    shear[1][0] = 0.25;
    EXPECT_EQ(choice(scene_with({shear})), Variant::Full);
    EXPECT_EQ(choice(scene_with({scl({1, 0, 1})})), Variant::Full);
}

TEST(VariantChoice, VariantsDeclareOnlyWhatTheyUse) {
    EXPECT_FALSE(info(Variant::Ambient).normals);
    EXPECT_TRUE(info(Variant::Rigid).normals);
    EXPECT_TRUE(info(Variant::Full).normals);
    const auto bytes = [](Variant v, bool materials) {
        ShaderFeatures f;
        f.variant = v;
        f.material_buffer = materials;
        return push_constant_bytes(f);
    };
    EXPECT_EQ(bytes(Variant::Ambient, false), 80u);  // model + colour
    EXPECT_EQ(bytes(Variant::Rigid, false), 80u);
    EXPECT_EQ(bytes(Variant::Rigid, true), 68u);     // model + material index
    EXPECT_EQ(bytes(Variant::Full, false), 128u);    // + normal matrix
    EXPECT_EQ(bytes(Variant::Full, true), 128u);
    EXPECT_EQ(parse_variant("rigid"), Variant::Rigid);
    EXPECT_FALSE(parse_variant("phong").has_value());
}

}  // namespace
}  // namespace lambert
