#include "io/standard_output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include <fcntl.h>
#include <unistd.h>

namespace lambert {
namespace {

int g_image_fd = STDOUT_FILENO;

}  // namespace

int image_output_fd() { return g_image_fd; }

void reserve_standard_output() {
    if (g_image_fd != STDOUT_FILENO) return;
    std::fflush(stdout);
    const int saved = ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3);
    if (saved < 0 || ::dup2(STDERR_FILENO, STDOUT_FILENO) < 0)
        throw std::runtime_error(std::string("cannot set standard output aside for the image: ") + std::strerror(errno));
    g_image_fd = saved;
}

}  // namespace lambert
