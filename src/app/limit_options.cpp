#include "app/limit_options.hpp"

#include <string>

namespace lambert {

void add_limit_options(CLI::App& cmd, SceneLimits& limits) {
    cmd.add_flag("--allow-outside-files", limits.files.allow_outside,
                 "Let files named inside a scene or model (glTF buffers, mtllib, mesh files) lie outside the folder "
                 "of the file that names them (default: refused)");
    cmd.add_option("--max-input-bytes", limits.files.max_bytes,
                   "Bytes read for one input, all its files together (each distinct file once)")
        ->capture_default_str()
        ->check(CLI::Range(uint64_t{1}, uint64_t{1} << 40));
    cmd.add_option("--max-draws", limits.max_draws, "Draws a scene may have, from every source")
        ->capture_default_str()
        ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 24));
    cmd.add_option("--max-triangles", limits.max_triangles, "Triangles drawn per frame, over all draws")
        ->capture_default_str()
        ->check(CLI::Range(uint64_t{1}, uint64_t{1} << 40));
}

}  // namespace lambert
