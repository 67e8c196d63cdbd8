#include "support/cli.hpp"

#include <cstdio>

#include <sys/wait.h>

namespace lambert::test {

CliResult run_lambert(const std::string& args, const std::string& prefix) {
    const std::string cmd = prefix + (prefix.empty() ? "" : " ") + LAMBERT_BINARY + " " + args + " 2>&1";
    CliResult r;
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return r;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
    const int status = pclose(p);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

}  // namespace lambert::test
