// `lambert diff A B [--threshold T] [--allowed P] [--diff FILE]`: two image files (PNG 8/16,
// OpenEXR) compared as `render --ref` compares a render with its reference (app/reference_check.hpp).
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/reference_check.hpp"
#include "image/image_read.hpp"
#include "image/output_format.hpp"

namespace lambert {
namespace {

struct DiffArgs {
    std::string image;
    std::string reference;
    ReferenceOptions options;
};

int run_diff(const DiffArgs& a) {
    try {
        check_reference_options(a.options);
    } catch (const OutputFormatError& e) {
        std::fprintf(stderr, "lambert: %s\n", e.what());
        return kExitUsage;
    }
    const DecodedImage image = read_image(a.image);
    return compare_with_reference(image.pixels.view(), a.image, a.reference, a.options.diff, a.options.compare);
}

}  // namespace

Action add_diff_command(CLI::App& app) {
    auto args = std::make_shared<DiffArgs>();
    CLI::App* cmd = app.add_subcommand(
        "diff", "Compare an image with a reference (PNG 8/16-bit, OpenEXR): exit 0 when they match, 8 when they differ");
    cmd->add_option("image", args->image, "The image to check (.png or .exr)")->required();
    cmd->add_option("reference", args->reference, "The reference image (.png or .exr)")->required();
    add_diff_options(*cmd, args->options);
    return [args] { return run_diff(*args); };
}

}  // namespace lambert
