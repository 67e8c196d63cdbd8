// libFuzzer target: glTF and GLB files (lambert::load_scene, as the CLI loads them).
// An input must load or be refused with InputError; anything else (a crash, a sanitizer report,
// another exception, a timeout, more memory than the run allows) is a finding. See fuzz/README.md.
#include <cstddef>
#include <cstdint>

#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    lambert::fuzz::load_input(lambert::fuzz::Format::Gltf, data, size);
    return 0;
}
