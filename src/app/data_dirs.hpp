// Where lambert finds the files it reads at run time besides its inputs: the GLSL sources
// (`check-shaders`, the viewer's reload key) and the models `bench perf` uses.
//
// Lookup order for a data folder NAME ("shaders", "assets"); the first that exists wins:
//   1. <folder of the running executable>/../share/lambert/NAME (build_info::data_from_bin()):
//      the installed layout, P/bin/lambert -> P/share/lambert/NAME. Relative to the binary, so an
//      installed tree works from any working folder and wherever the prefix is moved.
//   2. <source tree>/NAME, only when the running executable lies in the build folder CMake
//      configured (a development build run from its build tree, where edits to shaders/ are
//      seen at once). An installed or copied binary never reads the tree it was built from.
// The working folder plays no part. Options that name a file or folder (--shader-dir, --model)
// bypass the lookup.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lambert {

struct DataLookup {
    std::optional<std::filesystem::path> found;  // the first candidate that is a folder
    std::vector<std::filesystem::path> tried;    // every candidate, in lookup order
    // "looked in A, B": for messages when nothing was found.
    std::string tried_text() const;
};

DataLookup find_data_dir(std::string_view name);

// The running executable (/proc/self/exe, links resolved); "lambert" when it cannot be read.
std::filesystem::path running_executable();

}  // namespace lambert
