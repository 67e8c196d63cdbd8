// The one place where errors become messages and exit codes (the table in app/exit_codes.hpp):
// main() runs every subcommand through it, and `render --summary` too, to record how the task
// ended.
#pragma once

#include <functional>
#include <string>

namespace lambert {

// Runs `action` and returns its exit code; an exception escaping it is printed to stderr as
// "lambert: <message>" and becomes its code (Interrupted 130/143/124, CameraRequestError 2, InputError and ImageReadError 3,
// ImageFileError 4, NoDeviceError 5, VulkanError 6, anything else 1). `message`, when given,
// receives the printed text without the "lambert: " prefix and the newline.
int run_reporting_errors(const std::function<int()>& action, std::string* message = nullptr);

}  // namespace lambert
