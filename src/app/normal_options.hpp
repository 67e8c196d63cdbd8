// How OBJ faces without normals get them, for `render` and `view` (docs/models.md#obj-normals):
// --flat-normals (every such face flat) or --smooth-angle DEG (smoothed across edges whose faces
// differ by at most DEG degrees); neither: the file's `s` groups, flat without any.
#pragma once

#include "scene/model_import.hpp"

namespace CLI { class App; class Option; }

namespace lambert {

class NormalOptions {
public:
    // Registers the two options on `cmd` (they exclude each other); the object must outlive the parse.
    void add_to(CLI::App& cmd);
    // After parsing: sets options.obj_flat_normals and options.obj_smooth_angle.
    void apply(ImportOptions& options) const;

private:
    bool flat_ = false;
    double angle_ = 0.0;
    CLI::Option* angle_option_ = nullptr;
};

}  // namespace lambert
