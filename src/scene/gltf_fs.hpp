// tinygltf's file access, routed through InputFiles (scene/input_files.hpp): an external buffer
// is opened beneath the model's folder, counted against the input's byte budget, and nothing is
// looked up in the working directory; writing is refused. tinygltf reads no image file: those
// are opened and decoded by scene/gltf_textures.hpp, when a material uses them.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "scene/input_files.hpp"
#include "scene/tinygltf.hpp"

namespace lambert {

// tinygltf looks an external buffer or image up as JoinPath(basedir, uri), then as
// JoinPath(".", uri). lambert passes this base folder name, which no real path has, so that the
// callbacks see the uri itself and open it beneath the model's folder through InputFiles; the
// second, working-directory lookup is refused.
extern const std::string kGltfBaseMark;

struct GltfFsContext {
    InputFiles& files;
    const InputFile& gltf;
    std::set<std::string> image_only;  // uris, decoded as tinygltf does, of images but no buffer
    std::string refusal;               // the first InputError of a read, reported as it is
    uint64_t delivered = 0;            // bytes handed to tinygltf, every copy counted
};

// The callbacks for `ctx` (which must outlive the loader's use of them).
tinygltf::FsCallbacks gltf_fs_callbacks(GltfFsContext& ctx);

}  // namespace lambert
