// Model import, glTF and GLB: geometry, hierarchy, materials, limits.
// CPU only: import_model is called directly on the copies under assets/models and tests/data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "scene/input_error.hpp"
#include "support/import_util.hpp"

using namespace lambert;
using namespace lambert::test;

// ---- glTF / GLB ----

TEST(Import, TriangleCountsOfEveryModel) {
    const std::map<std::string, std::size_t> expected = {
        {"box/Box.gltf", 12},
        {"box/Box.glb", 12},
        {"box-interleaved/BoxInterleaved.gltf", 12},
        {"box-interleaved/BoxInterleaved.glb", 12},
        {"suzanne/Suzanne.gltf", 3936},
        {"simple-meshes/SimpleMeshes.gltf", 2},
        {"simple-sparse-accessor/SimpleSparseAccessor.gltf", 12},
        {"triangle-without-indices/TriangleWithoutIndices.gltf", 1},
        {"two-sided-plane/TwoSidedPlane.gltf", 2},
        {"mesh-primitive-mode/Mesh_PrimitiveMode_04.gltf", 2},
        {"mesh-primitive-mode/Mesh_PrimitiveMode_05.gltf", 2},
        {"mesh-primitive-mode/Mesh_PrimitiveMode_06.gltf", 2},
        {"mesh-primitive-mode/Mesh_PrimitiveMode_11.gltf", 2},
        {"mesh-primitive-mode/Mesh_PrimitiveMode_12.gltf", 2},
        {"mesh-primitive-mode/Mesh_PrimitiveMode_13.gltf", 2},
        {"mesh-primitive-mode/Mesh_PrimitiveMode_14.gltf", 2},
        {"mesh-primitive-mode/Mesh_PrimitiveMode_15.gltf", 2},
        {"spot-obj/spot.obj", 5856},
        {"obj-edge/cube.obj", 12},
        {"obj-edge/trimesh_cube.OBJ", 12},
        {"obj-edge/trimesh_negative_indices.obj", 12},
        {"obj-edge/concave_polygon.obj", 64},
        {"obj-edge/cornell_box.obj", 36},
        {"obj-edge/smoothing-group-two-squares.obj", 3},
        {"obj-edge/catmark_torus_creases0.obj", 64},
        {"obj-edge/leading-decimal-dot-issue-201.obj", 1},
        {"obj-edge/leading-zero-in-exponent-notation-issue-210.obj", 1},
        {"obj-edge/number_formats.obj", 1},
        {"obj-edge/multiple_spaces.obj", 1},
        {"obj-edge/trimesh_polygonfaces.obj", 3},
    };
    for (const auto& [rel, count] : expected) {
        SCOPED_TRACE(rel);
        const Scene s = load(model_path(rel));
        EXPECT_EQ(triangles(s), count);
        expect_well_formed(s);
    }
}

TEST(Import, MeshUsedByTwoNodesIsStoredOnce) {
    const Scene s = load(model_path("simple-meshes/SimpleMeshes.gltf"));
    ASSERT_EQ(s.draws.size(), 2u);
    EXPECT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.draws[0].mesh, s.draws[1].mesh);
    EXPECT_NE(s.draws[0].model, s.draws[1].model);  // the second node is translated
}

TEST(Import, NodeTransformsComposeWithTheStack) {
    Scene s;
    ModelStack stack;
    stack.translate({1, 2, 3});
    const glm::dmat4 before = stack.top();
    import_model(model_path("box/Box.gltf"), stack, s, std::nullopt, {});
    EXPECT_EQ(stack.depth(), 0u);
    EXPECT_EQ(stack.top(), before);
    ASSERT_EQ(s.draws.size(), 1u);
    // Box.gltf: root node matrix = rotation of -90 degrees about X (Y-up to Z-up), child has the mesh.
    const glm::dmat4 node(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1);
    const glm::dmat4 want = before * node;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(s.draws[0].model[c][r], want[c][r], 1e-12);
}

TEST(Import, GlbAndInterleavedGiveTheSameBox) {
    const auto box = fingerprint(world_triangles(load(model_path("box/Box.gltf"))), true);
    EXPECT_EQ(fingerprint(world_triangles(load(model_path("box/Box.glb"))), true), box);
    EXPECT_EQ(fingerprint(world_triangles(load(model_path("box-interleaved/BoxInterleaved.gltf"))), false),
              fingerprint(world_triangles(load(model_path("box-interleaved/BoxInterleaved.glb"))), false));
    // BoxInterleaved is Box with POSITION and NORMAL interleaved in one byteStride view.
    EXPECT_EQ(fingerprint(world_triangles(load(model_path("box-interleaved/BoxInterleaved.gltf"))), true), box);
}

TEST(Import, NonIndexedTriangle) {
    const Scene s = load(model_path("triangle-without-indices/TriangleWithoutIndices.gltf"));
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].positions.size(), 3u);
    EXPECT_EQ(s.meshes[0].indices, (std::vector<uint32_t>{0, 1, 2}));
}

TEST(Import, SparseAccessorValuesAreApplied) {
    const Scene s = load(model_path("simple-sparse-accessor/SimpleSparseAccessor.gltf"));
    ASSERT_EQ(s.meshes.size(), 1u);
    // Decode the file's own buffer: 14 base positions at byte 72, 3 sparse u16 indices at 240,
    // their replacement VEC3 values at 248. Flat normals un-index the mesh, so look positions up.
    const std::string bin = read_text(model_path("simple-sparse-accessor/SimpleSparseAccessor.bin"));
    ASSERT_EQ(bin.size(), 284u);
    std::vector<glm::vec3> want(14);
    std::memcpy(want.data(), bin.data() + 72, 14 * sizeof(glm::vec3));
    uint16_t idx[3];
    std::memcpy(idx, bin.data() + 240, sizeof idx);
    glm::vec3 val[3];
    std::memcpy(val, bin.data() + 248, sizeof val);
    for (int k = 0; k < 3; ++k) {
        ASSERT_LT(idx[k], 14);
        EXPECT_NE(want[idx[k]], val[k]);  // the substitution changes something
        want[idx[k]] = val[k];
    }
    const auto& got = s.meshes[0].positions;
    for (const glm::vec3& w : want) EXPECT_NE(std::find(got.begin(), got.end(), w), got.end()) << w.x << ',' << w.y;
    for (const glm::vec3& g : got) EXPECT_NE(std::find(want.begin(), want.end(), g), want.end()) << g.x << ',' << g.y;
}

// Missing normals: every triangle gets its own vertices with the face normal, pointing to the
// side from which the triangle runs counter-clockwise.
void expect_flat(const Scene& s) {
    const auto tris = world_triangles(s);
    ASSERT_FALSE(tris.empty());
    for (const Tri& t : tris) {
        const glm::dvec3 face = area_normal(t.p[0], t.p[1], t.p[2]);
        if (glm::length(face) < 1e-9) continue;
        for (const glm::dvec3& n : t.n) {
            EXPECT_NEAR(glm::dot(n, t.p[1] - t.p[0]), 0.0, 1e-5);
            EXPECT_NEAR(glm::dot(n, t.p[2] - t.p[0]), 0.0, 1e-5);
            EXPECT_GT(glm::dot(n, face), 0.0);
        }
    }
}

TEST(Import, FlatNormalsArePerpendicularToTheirTriangles) {
    expect_flat(load(model_path("simple-meshes/SimpleMeshes.gltf")));
    expect_flat(load(model_path("triangle-without-indices/TriangleWithoutIndices.gltf")));
    ImportOptions flat;
    flat.obj_flat_normals = true;
    const Scene spot = load(model_path("spot-obj/spot.obj"), std::nullopt, flat);
    EXPECT_EQ(spot.meshes[0].positions.size(), 3 * triangles(spot));
    expect_flat(spot);
}

// spot.obj has neither normals nor `s` lines: flat by default (each corner carries its face's
// normal), smooth with a crease angle of 180 degrees.
TEST(Import, ObjWithoutNormalsOrGroupsIsFlatByDefault) {
    const Scene s = load(model_path("spot-obj/spot.obj"));
    ASSERT_EQ(s.meshes.size(), 1u);
    const auto tris = world_triangles(s);
    for (const Tri& t : tris)
        for (const glm::dvec3& n : t.n) ASSERT_LT(glm::length(n - glm::normalize(area_normal(t.p[0], t.p[1], t.p[2]))), 1e-6);

    ImportOptions smooth;
    smooth.obj_smooth_angle = 180.0;
    std::size_t agree = 0, faceted = 0;
    const auto soft = world_triangles(load(model_path("spot-obj/spot.obj"), std::nullopt, smooth));
    for (const Tri& t : soft)
        for (const glm::dvec3& n : t.n) {
            const glm::dvec3 face = glm::normalize(area_normal(t.p[0], t.p[1], t.p[2]));
            agree += glm::dot(n, face) > 0.0;
            faceted += glm::length(n - face) < 1e-6;
        }
    EXPECT_GT(agree, soft.size() * 3 * 97 / 100);  // smooth normals lean towards the faces
    EXPECT_LT(faceted, soft.size() * 3 / 100);     // and are not the faces' own
}

TEST(Import, StripsAndFansMatchTheTrianglesVersion) {
    const auto reference = world_triangles(load(model_path("mesh-primitive-mode/Mesh_PrimitiveMode_06.gltf")));
    ASSERT_EQ(reference.size(), 2u);
    const glm::dvec3 facing = glm::normalize(area_normal(reference[0].p[0], reference[0].p[1], reference[0].p[2]));
    for (const char* file : {"04", "05", "11", "12", "13", "14", "15"}) {
        SCOPED_TRACE(file);
        const auto tris = world_triangles(load(model_path(std::string("mesh-primitive-mode/Mesh_PrimitiveMode_") + file + ".gltf")));
        ASSERT_EQ(tris.size(), reference.size());
        EXPECT_NEAR(total_area(tris), total_area(reference), 1e-6);
        for (const Tri& t : tris) EXPECT_GT(glm::dot(area_normal(t.p[0], t.p[1], t.p[2]), facing), 0.0);  // same winding
    }
}

TEST(Import, PointAndLineModesAreRefused) {
    for (const char* file : {"00", "01", "02", "03", "07", "08", "09", "10"}) {
        const std::string name = std::string("Mesh_PrimitiveMode_") + file + ".gltf";
        SCOPED_TRACE(name);
        try {
            load(model_path("mesh-primitive-mode/" + name));
            ADD_FAILURE() << "no InputError";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("is not supported: lambert draws triangles only"), std::string::npos) << e.what();
        }
    }
}

TEST(Import, MaterialColourDoubleSidedAndOverride) {
    const Scene box = load(model_path("box/Box.gltf"));
    EXPECT_NEAR(box.draws[0].material.diffuse.r, 0.8, 1e-6);
    EXPECT_EQ(box.draws[0].material.diffuse.g, 0.0);
    EXPECT_FALSE(box.draws[0].double_sided);
    EXPECT_TRUE(load(model_path("two-sided-plane/TwoSidedPlane.gltf")).draws[0].double_sided);
    const glm::dvec3 teal(0.1, 0.6, 0.5);
    for (const char* rel : {"box/Box.gltf", "obj-edge/cube.obj"})
        for (const Draw& d : load(model_path(rel), teal).draws) EXPECT_EQ(d.material, Material::colored(teal));
}

// A one-triangle glTF with its buffer in a data URI; `nodes` and `extra` are spliced in.
std::string tiny_gltf(const std::string& nodes, const std::string& extra = "") {
    // 3 float positions (0,0,0) (1,0,0) (0,1,0), base64.
    const std::string b64 = "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":)" + nodes +
           R"(,"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],)"
           R"("bufferViews":[{"buffer":0,"byteLength":36}],"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)" +
           b64 + "\"}]" + extra + "}";
}

TEST(Import, DirectionalLightPointsAlongTheNodesPlusZ) {
    TempDir dir;
    // Node 0 turns 90 degrees about X: its +Z axis becomes -Y.
    const std::string nodes = R"([{"rotation":[0.7071067811865476,0,0,0.7071067811865476],"children":[1],)"
                              R"("extensions":{"KHR_lights_punctual":{"light":0}}},{"mesh":0}])";
    const std::string lights = R"(,"extensionsUsed":["KHR_lights_punctual"],"extensions":{"KHR_lights_punctual":{"lights":[)"
                               R"({"type":"directional","color":[1,0.5,0.25],"intensity":2},{"type":"point"}]}})";
    const Scene s = load(dir.write("light.gltf", tiny_gltf(nodes, lights)));
    ASSERT_EQ(s.lighting.lights.size(), 1u);
    EXPECT_EQ(s.lighting.lights[0].type, LightType::Directional);
    EXPECT_NEAR(s.lighting.lights[0].direction.x, 0.0, 1e-12);
    EXPECT_NEAR(s.lighting.lights[0].direction.y, -1.0, 1e-12);
    EXPECT_NEAR(s.lighting.lights[0].direction.z, 0.0, 1e-12);
    EXPECT_EQ(s.lighting.lights[0].diffuse, glm::dvec3(2.0, 1.0, 0.5));
    EXPECT_EQ(s.lighting.lights[0].specular, glm::dvec3(2.0, 1.0, 0.5));
    EXPECT_EQ(s.lighting.lights[0].ambient, glm::dvec3(0.0));
}

const std::string kLightsExt = R"(,"extensionsUsed":["KHR_lights_punctual"],"extensions":{"KHR_lights_punctual":{"lights":[)";

// Point and spot lights at the node's world origin, the spot along the node's -Z; a scaled
// parent moves them but does not scale range or cone (KHR_lights_punctual).
TEST(Import, PointAndSpotLightsFollowTheirNodes) {
    TempDir dir;
    const std::string nodes =
        std::string(R"([{"mesh":0},)") +
        // 1: parent, translation (10, 0, 0), scale (2, 1, 1); children 2 and 3.
        R"({"translation":[10,0,0],"scale":[2,1,1],"children":[2,3]},)"
        // 2: point light at local (1, 2, 3): world (10 + 2, 2, 3).
        R"({"translation":[1,2,3],"extensions":{"KHR_lights_punctual":{"light":0}}},)"
        // 3: spot light at local (0, 5, 0), turned 45 degrees about Y (the quaternion holds sin and
        // cos of 22.5 degrees): -Z -> (-sin 45, 0, -cos 45),
        // then scaled by (2, 1, 1): (-2 sin 45, 0, -cos 45) ~ (-2, 0, -1) / sqrt 5.
        R"({"translation":[0,5,0],"rotation":[0,0.3826834323650898,0,0.9238795325112867)"
        R"(],"extensions":{"KHR_lights_punctual":{"light":1}}},)"
        // 4: spot light with the default cone, turned 90 degrees about X: -Z -> +Y.
        R"({"rotation":[0.7071067811865476,0,0,0.7071067811865476],"extensions":{"KHR_lights_punctual":{"light":2}}}])";
    const std::string lights = kLightsExt +
                               R"({"type":"point","color":[1,0.5,0.25],"intensity":4,"range":6},)"
                               R"({"type":"spot","intensity":3,"spot":{"innerConeAngle":0.25,"outerConeAngle":0.5}},)"
                               R"({"type":"spot","spot":{}}]}})";
    std::string text = tiny_gltf(nodes, lights);
    text.replace(text.find(R"("scenes":[{"nodes":[0]}])"), 24, R"("scenes":[{"nodes":[0,1,4]}])");
    const Scene s = load(dir.write("lights.gltf", text));
    ASSERT_EQ(s.lighting.lights.size(), 3u);

    const Light& p = s.lighting.lights[0];
    EXPECT_EQ(p.type, LightType::Point);
    EXPECT_NEAR(p.position.x, 12.0, 1e-12);
    EXPECT_NEAR(p.position.y, 2.0, 1e-12);
    EXPECT_NEAR(p.position.z, 3.0, 1e-12);
    EXPECT_EQ(p.attenuation, glm::dvec3(0, 0, 1)) << "inverse square";
    EXPECT_EQ(p.range, 6.0) << "the parent's scale does not scale the range";
    EXPECT_EQ(p.diffuse, glm::dvec3(4, 2, 1));
    EXPECT_EQ(p.specular, glm::dvec3(4, 2, 1));
    EXPECT_EQ(p.ambient, glm::dvec3(0.0));
    EXPECT_EQ(p.spot_cutoff, 180.0);

    const Light& a = s.lighting.lights[1];
    EXPECT_EQ(a.type, LightType::Spot);
    EXPECT_NEAR(a.position.x, 10.0, 1e-12);
    EXPECT_NEAR(a.position.y, 5.0, 1e-12);
    EXPECT_NEAR(a.position.z, 0.0, 1e-12);
    const double sin45 = std::sqrt(0.5);
    const glm::dvec3 want = glm::normalize(glm::dvec3(-2 * sin45, 0, -sin45));  // = (-2, 0, -1) / sqrt 5
    EXPECT_NEAR(a.spot_direction.x, -2 / std::sqrt(5.0), 1e-6);
    EXPECT_NEAR(a.spot_direction.z, -1 / std::sqrt(5.0), 1e-6);
    EXPECT_NEAR(a.spot_direction.x, want.x, 1e-6);
    EXPECT_NEAR(a.spot_direction.y, 0.0, 1e-12);
    EXPECT_NEAR(glm::length(a.spot_direction), 1.0, 1e-12);
    EXPECT_NEAR(a.spot_cutoff, 28.64788975654116, 1e-12) << "outerConeAngle in degrees";
    EXPECT_NEAR(a.spot_inner_cutoff, 14.32394487827058, 1e-12) << "innerConeAngle in degrees";
    EXPECT_EQ(a.spot_exponent, 0.0);
    EXPECT_TRUE(std::isinf(a.range)) << "no range: no window";
    EXPECT_EQ(a.attenuation, glm::dvec3(0, 0, 1));
    EXPECT_EQ(a.diffuse, glm::dvec3(3.0));

    const Light& d = s.lighting.lights[2];
    EXPECT_EQ(d.type, LightType::Spot);
    EXPECT_NEAR(d.spot_direction.x, 0.0, 1e-12);
    EXPECT_NEAR(d.spot_direction.y, 1.0, 1e-12);
    EXPECT_NEAR(d.spot_direction.z, 0.0, 1e-12);
    EXPECT_NEAR(d.spot_cutoff, 45.0, 1e-9) << "outerConeAngle defaults to pi/4 (tinygltf: 0.7853981634)";
    EXPECT_EQ(d.spot_inner_cutoff, 0.0) << "innerConeAngle defaults to 0";
    EXPECT_EQ(d.position, glm::dvec3(0.0));
}

TEST(Import, BadLightsAreRefusedNamingTheLight) {
    TempDir dir;
    const auto refused = [&](const std::string& light, const std::string& expect) {
        SCOPED_TRACE(light);
        const std::string nodes = R"([{"mesh":0},{"extensions":{"KHR_lights_punctual":{"light":1}}}])";
        std::string text = tiny_gltf(nodes, kLightsExt + R"({"type":"point"},)" + light + "]}}");
        text.replace(text.find(R"("scenes":[{"nodes":[0]}])"), 24, R"("scenes":[{"nodes":[0,1]}])");
        try {
            load(dir.write("bad-light.gltf", text));
            ADD_FAILURE() << "no InputError";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("KHR_lights_punctual light 1 (used by node 1): " + expect), std::string::npos) << e.what();
        }
    };
    const std::string cone = "spot cone angles must satisfy 0 <= innerConeAngle < outerConeAngle <= pi/2";
    refused(R"({"type":"spot","spot":{"innerConeAngle":0.5,"outerConeAngle":0.25}})", cone);  // swapped
    refused(R"({"type":"spot","spot":{"innerConeAngle":0.5,"outerConeAngle":0.5}})", cone);   // equal
    refused(R"({"type":"spot","spot":{"outerConeAngle":1.6}})", cone);                        // beyond pi/2
    refused(R"({"type":"spot","spot":{"innerConeAngle":-0.1}})", cone);
    refused(R"({"type":"point","range":-1})", "range must be > 0");
    refused(R"({"type":"point","intensity":-1})", "intensity must be finite and >= 0");
    refused(R"({"type":"directional","color":[1,-1,1]})", "color must be finite and >= 0");
    refused(R"({"type":"directional","color":[1,1]})", "color must have 3 numbers");
    refused(R"({"type":"area"})", "unknown type 'area' (allowed: directional, point, spot)");
    // The edges that are allowed: outer = pi/2, inner = 0.
    const std::string nodes = R"([{"mesh":0},{"extensions":{"KHR_lights_punctual":{"light":0}}}])";
    std::string ok = tiny_gltf(nodes, kLightsExt + R"({"type":"spot","spot":{"innerConeAngle":0,"outerConeAngle":1.5707963267948966}}]}})");
    ok.replace(ok.find(R"("scenes":[{"nodes":[0]}])"), 24, R"("scenes":[{"nodes":[0,1]}])");
    const Scene s = load(dir.write("edge.gltf", ok));
    ASSERT_EQ(s.lighting.lights.size(), 1u);
    EXPECT_NEAR(s.lighting.lights[0].spot_cutoff, 90.0, 1e-12);
    EXPECT_LE(s.lighting.lights[0].spot_cutoff, 90.0);
}

// Each node that uses a light makes one: a file of 100,000 such nodes is refused when the 257th
// is met, not after 100,000 lights were built.
TEST(Import, MoreThan256LightsAreRefusedWhileReading) {
    TempDir dir;
    const auto file = [&](int n) {
        std::string nodes = R"([{"mesh":0})", roots = "0";
        for (int i = 1; i <= n; ++i) {
            nodes += R"(,{"extensions":{"KHR_lights_punctual":{"light":0}}})";
            roots += "," + std::to_string(i);
        }
        std::string text = tiny_gltf(nodes + "]", kLightsExt + R"({"type":"directional"}]}})");
        text.replace(text.find(R"("scenes":[{"nodes":[0]}])"), 24, R"("scenes":[{"nodes":[)" + roots + "]}]");
        return dir.write("many-" + std::to_string(n) + ".gltf", text);
    };
    EXPECT_EQ(load(file(256)).lighting.lights.size(), 256u);
    for (const int n : {257, 100000}) {
        try {
            load(file(n));
            ADD_FAILURE() << n << " lights accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("more than 256 KHR_lights_punctual lights (each node using one counts); at most 256 are supported"),
                      std::string::npos) << e.what();
        }
    }
}

// tiny_gltf with the primitive using material 0 and `materials` (a JSON array) spliced in.
std::string material_gltf(const std::string& materials, const std::string& extra = "") {
    std::string text = tiny_gltf(R"([{"mesh":0}])", R"(,"materials":)" + materials + extra);
    text.replace(text.find(R"({"attributes":{"POSITION":0}})"), 29, R"({"attributes":{"POSITION":0},"material":0})");
    return text;
}

TEST(Import, EmissiveAndUnlitMaterials) {
    TempDir dir;
    const Material plain = load(dir.write("plain.gltf", material_gltf(R"([{"pbrMetallicRoughness":{"baseColorFactor":[0.5,0.25,1,1]}}])")))
                               .draws.at(0).material;
    EXPECT_EQ(plain, Material::colored({0.5, 0.25, 1})) << "no emission, no specular";

    const Material glow = load(dir.write("emissive.gltf", material_gltf(R"([{"emissiveFactor":[1,0.5,0.25]}])"))).draws.at(0).material;
    EXPECT_EQ(glow.emission, glm::dvec3(1, 0.5, 0.25));
    EXPECT_EQ(glow.diffuse, glm::dvec3(1.0)) << "baseColorFactor defaults to white";
    EXPECT_EQ(glow.specular, glm::dvec3(0.0));

    const Material strong = load(dir.write("strength.gltf", material_gltf(
                                     R"([{"emissiveFactor":[1,0.5,0.25],"extensions":{"KHR_materials_emissive_strength":{"emissiveStrength":8}}}])",
                                     R"(,"extensionsUsed":["KHR_materials_emissive_strength"])")))
                                .draws.at(0).material;
    EXPECT_EQ(strong.emission, glm::dvec3(8, 4, 2)) << "emissiveFactor x emissiveStrength";

    const Material unlit = load(dir.write("unlit.gltf", material_gltf(
                                    R"([{"pbrMetallicRoughness":{"baseColorFactor":[0.2,0.4,0.6,1]},"emissiveFactor":[1,1,1],"extensions":{"KHR_materials_unlit":{}}}])",
                                    R"(,"extensionsUsed":["KHR_materials_unlit"],"extensionsRequired":["KHR_materials_unlit"])")))
                               .draws.at(0).material;
    EXPECT_EQ(unlit.emission, glm::dvec3(0.2, 0.4, 0.6)) << "unlit: the base colour, whatever the lights";
    EXPECT_EQ(unlit.ambient, glm::dvec3(0.0));
    EXPECT_EQ(unlit.diffuse, glm::dvec3(0.0));
    EXPECT_EQ(unlit.specular, glm::dvec3(0.0));

    try {
        load(dir.write("bad-strength.gltf", material_gltf(R"([{"extensions":{"KHR_materials_emissive_strength":{"emissiveStrength":-1}}}])")));
        ADD_FAILURE() << "negative emissiveStrength accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("material 0: KHR_materials_emissive_strength.emissiveStrength must be finite and >= 0"),
                  std::string::npos) << e.what();
    }
    // An override replaces the whole material, emission included.
    Scene s;
    ModelStack stack;
    Material shiny = Material::colored({0, 1, 0});
    shiny.specular = glm::dvec3(1.0);
    shiny.shininess = 20;
    import_model(dir.write("over.gltf", material_gltf(R"([{"emissiveFactor":[1,1,1]}])")), stack, s, shiny, {});
    EXPECT_EQ(s.draws.at(0).material, shiny);
}

TEST(Import, DeepHierarchyIsLimited) {
    TempDir dir;
    const auto chain = [](int n) {
        std::string s = "[";
        for (int i = 0; i < n; ++i) s += (i ? "," : "") + (i + 1 < n ? R"({"children":[)" + std::to_string(i + 1) + "]}" : std::string(R"({"mesh":0})"));
        return s + "]";
    };
    // Depth counts edges from the root: 1,001 nodes in a chain are depth 1,000, the most allowed.
    EXPECT_EQ(triangles(load(dir.write("ok.gltf", tiny_gltf(chain(1001))))), 1u);
    EXPECT_THROW(load(dir.write("one-more.gltf", tiny_gltf(chain(1002)))), InputError);
    try {
        load(dir.write("deep.gltf", tiny_gltf(chain(100000))));
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("deeper than"), std::string::npos) << e.what();
    }
}

// Draws come out in pre-order, children in the order listed, each with its ancestors' transforms.
TEST(Import, DrawsFollowTheHierarchyInPreOrder) {
    TempDir dir;
    const std::string nodes = R"([{"children":[2,1],"mesh":0,"translation":[1,0,0]},)"
                              R"({"mesh":0,"translation":[0,10,0]},)"
                              R"({"children":[3],"mesh":0,"translation":[0,100,0]},)"
                              R"({"mesh":0,"translation":[0,0,1000]}])";
    const Scene s = load(dir.write("order.gltf", tiny_gltf(nodes)));
    ASSERT_EQ(s.draws.size(), 4u);
    const double expected[4][3] = {{1, 0, 0}, {1, 100, 0}, {1, 100, 1000}, {1, 10, 0}};
    for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 3; ++k) EXPECT_EQ(s.draws[static_cast<std::size_t>(i)].model[3][k], expected[i][k]) << "draw " << i;
}

TEST(Import, GeometryChangingRequiredExtensionIsRefused) {
    TempDir dir;
    const std::string ext = R"(,"extensionsUsed":["KHR_draco_mesh_compression"],"extensionsRequired":["KHR_draco_mesh_compression"])";
    try {
        load(dir.write("draco.gltf", tiny_gltf(R"([{"mesh":0}])", ext)));
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("KHR_draco_mesh_compression"), std::string::npos) << e.what();
    }
}

TEST(Import, DeeplyNestedJsonIsRefused) {
    TempDir dir;
    const std::string nest = std::string(100000, '[') + std::string(100000, ']');
    EXPECT_THROW(load(dir.write("nest.gltf", tiny_gltf(R"([{"mesh":0}])", R"(,"extras":)" + nest))), InputError);
}

TEST(Import, FailureLeavesSceneAndStackUnchanged) {
    Scene s;
    ModelStack stack;
    import_model(model_path("box/Box.gltf"), stack, s, std::nullopt, {});
    stack.push();
    stack.scale({2, 2, 2});
    const glm::dmat4 top = stack.top();
    EXPECT_THROW(import_model(bad_dir() / "gltf/IndexOutOfRange.gltf", stack, s, std::nullopt, {}), InputError);
    EXPECT_THROW(import_model(bad_dir() / "obj/assimp_malformed_oob_indices.obj", stack, s, std::nullopt, {}), InputError);
    EXPECT_EQ(stack.depth(), 1u);
    EXPECT_EQ(stack.top(), top);
    EXPECT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.draws.size(), 1u);
}

TEST(Import, UnknownExtensionAndMissingFile) {
    EXPECT_THROW(load(model_path("box/LICENSE.md")), InputError);
    try {
        load(model_path("box/does-not-exist.glb"));
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("does-not-exist.glb"), std::string::npos);
    }
}


// glTF node matrices must be affine; a projective last row is refused (it would break the normal
// matrix, the mirrored-winding test and the closed-mesh near-plane test, which read the 3x3).
TEST(Import, ProjectiveNodeMatrixIsRefused) {
    TempDir dir;
    const std::string affine = R"([{"mesh":0,"matrix":[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,5,1]}])";
    EXPECT_EQ(triangles(load(dir.write("affine.gltf", tiny_gltf(affine)))), 1u);
    const std::string projective = R"([{"mesh":0,"matrix":[1,0,0,0, 0,1,0,0, 0,0,1,1, 0,0,5,1]}])";
    try {
        load(dir.write("projective.gltf", tiny_gltf(projective)));
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("node 0: matrix is not affine"), std::string::npos) << e.what();
    }
}
