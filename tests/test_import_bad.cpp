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
#include "support/bad_corpus.hpp"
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

