// One function per subcommand; each registers its options on the CLI11 app and returns the
// action to run after parsing.
#pragma once

#include <functional>

namespace CLI { class App; }

namespace lambert {

using Action = std::function<int()>;  // returns an ExitCode

Action add_render_command(CLI::App& app);
Action add_check_shaders_command(CLI::App& app);
Action add_diff_command(CLI::App& app);
// `bench`: a parent command; its subcommands are the benchmarks (`bench accuracy`).
Action add_bench_command(CLI::App& app);
Action add_view_command(CLI::App& app);  // only in builds with LAMBERT_VIEWER=ON

}  // namespace lambert
