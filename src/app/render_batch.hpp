// Batches: `lambert render a.glb b.obj scene.json -o '{model}.png'` renders several inputs in one
// process, in order, on one device with one renderer, so that the device is opened once and a
// pipeline shape is built once for all the inputs that have it (render/renderer.hpp). Each input
// gives exactly the bytes a run of its own gives (test_batch). docs/cli.md#batches.
#pragma once

#include <string>
#include <vector>

#include "render/output_name.hpp"

namespace lambert {

struct ReferenceOptions;

// Throws OutputFormatError (a usage error) when several inputs would write or compare the same
// file: more than one input needs {model} in every name that is used (-o when files are written,
// --ref and --diff), no `-o -`, and inputs whose {model} names are equal (a/car.glb and
// b/car.obj) are refused by name. One input: nothing to check.
void check_batch(const std::vector<std::string>& inputs, const OutputName& output, const ReferenceOptions& ref,
                 bool output_given, bool to_stdout);

}  // namespace lambert
