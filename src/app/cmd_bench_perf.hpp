// The `perf` subcommand of `lambert bench` (the benchmark itself is src/bench/perf_*):
//   lambert bench perf [--size WxH] [--frames N] [--runs N] [--quick] [--model FILE] [--out DIR]
//                      [--no-culling] [--validation] [--device TEXT]
#pragma once

#include "app/commands.hpp"

namespace CLI { class App; }

namespace lambert {

// Registers `perf` under `bench`, sets *command to it, and returns its action (an ExitCode).
Action add_bench_perf_command(CLI::App& bench, CLI::App** command);

}  // namespace lambert
