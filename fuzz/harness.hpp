// The one entry point shared by the libFuzzer targets (fuzz/fuzz_*.cpp) and the regression test
// that replays their findings (tests/test_fuzz_regressions.cpp), so both drive the loaders the
// same way.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace lambert::fuzz {

enum class Format {
    Scene,  // a scene file, through load_scene_file (written as in.json)
    Obj,    // a Wavefront OBJ, through load_scene as the CLI loads it (written as in.obj)
    Gltf,   // glTF or GLB (told apart by the "glTF" magic, as the loader does), through load_scene
};

// Format from a name: "scene", "obj" or "gltf"; throws std::invalid_argument otherwise.
Format format_from_name(const std::string& name);

// Loads `size` bytes of `format` the way the CLI would load a file: the bytes are written to a
// private temporary folder (the loaders take paths) and the loader is called on that file.
//
// The folder also holds, once per process, a copy of every file under assets/models/ and of the
// .bin/.mtl files under tests/data/bad/ (flattened, by file name), so that seeds which refer to
// "Box0.bin", "cube.mtl" or "Box.glb" find them. For Format::Obj, bytes after a line
// "#@mtl" are written to "fuzz.mtl" instead, so an input can carry its own material library
// ("mtllib fuzz.mtl").
//
// Returns true when the input loaded, false when it was refused with InputError (the contract
// for any input; the error's message is stored in `refusal` when given). Any other exception
// propagates: for the fuzzers that is a finding, like a crash or a sanitizer report.
bool load_input(Format format, const uint8_t* data, std::size_t size, std::string* refusal = nullptr);

// The temporary folder's path (created on first use, removed at exit).
const std::filesystem::path& work_dir();

}  // namespace lambert::fuzz
