#include "app/reference_check.hpp"

#include <cstdio>

#include <CLI/CLI.hpp>

#include "app/exit_codes.hpp"
#include "image/image_read.hpp"
#include "image/image_write.hpp"
#include "image/output_format.hpp"
#include "image/png_io.hpp"
#include "render/output_name.hpp"

namespace lambert {
namespace {

void add_threshold_options(CLI::App& cmd, ReferenceOptions& o, const std::string& prefix) {
    cmd.add_option(prefix + "threshold", o.compare.threshold,
                   "Largest allowed channel difference, in 8-bit steps (1 = 1/255; fractions allowed)")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 65535.0));
    cmd.add_option(prefix + "allowed", o.compare.allowed_percent,
                   "Percentage of pixels that may exceed the threshold (0 to 100)")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 100.0));
    cmd.add_option("--diff", o.diff, "Write a diff image (.png) here when the images differ");
}

}  // namespace

void add_reference_options(CLI::App& cmd, ReferenceOptions& o) {
    cmd.add_option("--ref", o.ref,
                   "Compare the image with this reference (.png or .exr; a name template like -o); exit 8 when it differs");
    add_threshold_options(cmd, o, "--ref-");
}

void add_diff_options(CLI::App& cmd, ReferenceOptions& o) { add_threshold_options(cmd, o, "--"); }

void check_reference_options(const ReferenceOptions& o) {
    if (!o.diff.empty() && output_spec_for(o.diff, "", 0, false, false).format != ImageFormat::png8)
        throw OutputFormatError("--diff '" + o.diff + "': the diff image is an 8-bit PNG (.png)");
}

void check_reference_request(const ReferenceOptions& o, uint32_t frames) {
    if (o.ref.empty()) {
        if (!o.diff.empty()) throw OutputFormatError("--diff needs --ref: it is the difference from the reference");
        return;
    }
    if (frames > 1)
        throw OutputFormatError("--ref compares one image; with --frames " + std::to_string(frames) +
                                ", write the frames and compare each with `lambert diff`");
    check_reference_options(o);
}

int compare_frame(const FramePixels& frame, const OutputSpec& spec, const ReferenceOptions& o, const std::string& model) {
    const DecodedImage written = decode_image(encode_image(frame, spec), "the render");
    const std::filesystem::path reference = OutputName(o.ref).path(0, 1, model);
    const std::filesystem::path diff = o.diff.empty() ? std::filesystem::path() : OutputName(o.diff).path(0, 1, model);
    return compare_with_reference(written.pixels.view(), "render", reference, diff, o.compare);
}

int compare_with_reference(const ImageViewF& image, const std::string& what, const std::filesystem::path& reference,
                           const std::filesystem::path& diff, const CompareOptions& options) {
    const DecodedImage ref = read_image(reference);
    const CompareResult r = compare_images(image, ref.pixels.view(), options);
    std::fprintf(stderr, "lambert: %s against %s: %s\n", what.c_str(), reference.c_str(), describe(r, options).c_str());
    if (r.passed) return kExitOk;
    if (!diff.empty() && r.same_size) {
        const RgbaImage d = diff_image(image, ref.pixels.view(), options);
        write_png(diff, d.view());
        std::fprintf(stderr, "lambert: diff image: %s\n", diff.c_str());
    }
    return kExitDiffers;
}

}  // namespace lambert
