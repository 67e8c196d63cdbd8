// Reference images (docs/reference-images.md): `render --ref FILE` and `lambert diff A B`. The
// metric is image/image_compare.hpp's: a pixel is off when its largest channel difference
// exceeds --ref-threshold (8-bit steps); the run fails, with exit 8, when more than
// --ref-allowed percent of the pixels are off. One line on stderr says which and by how much;
// on a failure the diff image goes to --diff when given.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "image/image.hpp"
#include "image/image_compare.hpp"
#include "image/output_format.hpp"

namespace CLI { class App; }

namespace lambert {

struct ReferenceOptions {
    std::string ref;   // render: the reference (a path or name template); empty: no comparison
    std::string diff;  // where the diff image goes on a failure (.png); empty: none
    CompareOptions compare;
};

// render's --ref, --ref-threshold, --ref-allowed and --diff.
void add_reference_options(CLI::App& cmd, ReferenceOptions& options);
// diff's --threshold, --allowed and --diff (the same meanings).
void add_diff_options(CLI::App& cmd, ReferenceOptions& options);

// Throws OutputFormatError (usage) for a --diff name that is not .png, or options out of range.
void check_reference_options(const ReferenceOptions& options);

// Throws OutputFormatError (usage) for --ref with several frames (a reference is one image),
// and for what check_reference_options refuses.
void check_reference_request(const ReferenceOptions& options, uint32_t frames);

// render --ref: the frame as its file holds it (encoded with `spec` in memory and decoded again,
// so quantization, clamping and straight alpha are those of the file) against the reference;
// --ref and --diff may be templates with {model}. Returns kExitOk or kExitDiffers.
int compare_frame(const FramePixels& frame, const OutputSpec& spec, const ReferenceOptions& options,
                  const std::string& model);

// Compares `image` (`what` names it in the message) with the reference file; prints the result
// line to stderr and writes the diff image to `diff` (when not empty) if they differ. Returns
// kExitOk or kExitDiffers. An unreadable reference is an ImageReadError (exit 3), an unwritable
// diff an ImageFileError (exit 4).
int compare_with_reference(const ImageViewF& image, const std::string& what, const std::filesystem::path& reference,
                           const std::filesystem::path& diff, const CompareOptions& options);

}  // namespace lambert
