// InputError: a scene or model file that cannot be used. The message names the file, the field
// or line where known, and the reason; the CLI prints it and exits with kExitInput.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace lambert {

class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Longest piece of any input that a message quotes.
inline constexpr std::size_t kMaxQuotedBytes = 200;

// `text` for an error message: control bytes (below 0x20, and 0x7F) as \xNN, cut after `max` bytes of
// input with the number of bytes left out, so that no message echoes a large or binary input.
std::string quote_input(std::string_view text, std::size_t max = kMaxQuotedBytes);

}  // namespace lambert
