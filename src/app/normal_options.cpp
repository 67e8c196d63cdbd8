#include "app/normal_options.hpp"

#include <CLI/CLI.hpp>

#include "app/number_option.hpp"

namespace lambert {

void NormalOptions::add_to(CLI::App& cmd) {
    CLI::Option* flat = cmd.add_flag("--flat-normals", flat_,
                                     "OBJ faces without normals are flat, whatever their smoothing groups say");
    angle_option_ = cmd.add_option("--smooth-angle", angle_,
                                   "OBJ faces without normals are smoothed across edges where their normals differ by at "
                                   "most DEG degrees (0 to 180; 180: smooth everywhere), instead of by the file's groups")
                        ->check(number_in(0.0, 180.0))
                        ->excludes(flat);
}

void NormalOptions::apply(ImportOptions& options) const {
    options.obj_flat_normals = flat_;
    if (angle_option_ && angle_option_->count() > 0) options.obj_smooth_angle = angle_;
}

}  // namespace lambert
