// InputError: a scene or model file that cannot be used. The message names the file, the field
// or line where known, and the reason; the CLI prints it and exits with kExitInput.
#pragma once

#include <stdexcept>
#include <string>

namespace lambert {

class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace lambert
