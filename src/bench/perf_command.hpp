// The `perf` subcommand of `lambert bench`:
//   lambert bench perf [--size WxH] [--frames N] [--runs N] [--quick] [--model FILE] [--out DIR]
//                      [--no-culling] [--validation] [--device TEXT]
#pragma once

#include <functional>

#include "bench/perf_types.hpp"

namespace CLI { class App; }

namespace lambert::bench {

// Registers `perf` under `bench` and returns its action (an exit code).
std::function<int()> add_perf_command(CLI::App& bench, CLI::App** command);

}  // namespace lambert::bench
