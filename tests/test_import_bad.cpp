// Model import of the malformed corpus (tests/data/bad): an InputError naming the file, or a correct import.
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

// ---- the malformed corpus: InputError naming the file, or (where usable) a correct import ----

std::vector<std::string> bad_files() {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(bad_dir())) {
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (ext == ".obj" || ext == ".gltf" || ext == ".glb") out.push_back(fs::relative(e.path(), bad_dir()).generic_string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

// The files of the corpus that are in fact usable, with their triangle counts.
const std::map<std::string, std::size_t>& usable_bad_files() {
    static const std::map<std::string, std::size_t> usable = {
        // A buffer given by data URI instead of the BIN chunk is allowed.
        {"glb/sdk_CubeNoBuffer.glb", 12},
        {"glb/tinygltf_zero-sized-bin-chunk-issue-440.glb", 1},
        // Their faults lie in texture fields, which are ignored.
        {"gltf/assimp_texcoord_crash.gltf", 10},
        {"gltf/wrongTypes/badExtension.gltf", 12},
        {"gltf/wrongTypes/badNumber.gltf", 12},
        {"gltf/wrongTypes/badUint.gltf", 12},
        // A scene name that is a number; a pbrMetallicRoughness that is an array (default colour).
        {"gltf/wrongTypes/badString.gltf", 12},
        {"gltf/wrongTypes/badObject.gltf", 12},
        // An empty `f` line and an unknown material (default colour).
        {"obj/assimp_malformed2_missing_material.obj", 10},
        {"obj/assimp_box_without_lineending.obj", 12},
        {"obj/tinyobj_issue-161-inconsistent-f.obj", 12},
        {"obj/tinyobj_issue-295-trianguation-failure.obj", 0},
        {"obj/tinyobj_missing_material_file.obj", 36},
        {"obj/trimesh_nancolor.obj", 12},  // NaN in vertex colours, which are ignored
        {"obj/trimesh_notenoughindices.obj", 1},  // the two-vertex face is dropped
        {"obj/trimesh_obj_with_no_face_in_chunk.obj", 1},
    };
    return usable;
}

class ImportBadCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(ImportBadCorpus, ThrowsInputErrorNamingTheFileOrImportsCorrectly) {
    const fs::path p = bad_dir() / GetParam();
    const auto usable = usable_bad_files().find(GetParam());
    try {
        const Scene s = load(p);
        ASSERT_NE(usable, usable_bad_files().end()) << "imported without error: " << triangles(s) << " triangles";
        if (usable->second != 0) {
            EXPECT_EQ(triangles(s), usable->second);
        }
        expect_well_formed(s);
    } catch (const InputError& e) {
        EXPECT_EQ(usable, usable_bad_files().end()) << "refused a usable file: " << e.what();
        EXPECT_NE(std::string(e.what()).find(p.filename().string()), std::string::npos) << e.what();
        std::printf("[ message  ] %s\n", e.what());
    }
}

INSTANTIATE_TEST_SUITE_P(Files, ImportBadCorpus, ::testing::ValuesIn(bad_files()), [](const auto& param_info) {
    std::string name = param_info.param;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
});

TEST(ImportBadCorpusListing, HasEveryFile) { EXPECT_GE(bad_files().size(), 59u); }

