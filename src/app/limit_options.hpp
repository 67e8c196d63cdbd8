// The command-line options of the trust model's budgets (docs/reliability.md), shared by the
// subcommands that load scenes: --allow-outside-files, --max-input-bytes, --max-draws,
// --max-triangles. They fill a SceneLimits whose defaults are the documented ones.
#pragma once

#include <CLI/CLI.hpp>

#include "scene/limits.hpp"

namespace lambert {

void add_limit_options(CLI::App& cmd, SceneLimits& limits);

}  // namespace lambert
