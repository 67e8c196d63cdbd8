// Running the real `lambert` binary from tests.
#pragma once

#include <string>

namespace lambert::test {

struct CliResult {
    int exit_code = -1;   // -1: killed by a signal, or the command could not start
    std::string output;   // stdout and stderr, interleaved
};

// Runs `<prefix> lambert <args>` through the shell. Both are shell text (quote paths); `prefix`
// holds environment assignments or a wrapper such as `timeout 60`.
CliResult run_lambert(const std::string& args, const std::string& prefix = "");

}  // namespace lambert::test
