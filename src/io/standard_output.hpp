// Standard output as an image stream (`-o -`): the image, and nothing else, goes to it.
#pragma once

namespace lambert {

// The descriptor that an output named "-" is written to: STDOUT_FILENO until
// reserve_standard_output() is called.
int image_output_fd();

// For a run whose image goes to standard output: moves that stream to a private duplicate
// (which image_output_fd() then returns) and points descriptor 1 at standard error, so that any
// later print to stdout (a message, a library's diagnostics) lands on stderr and cannot corrupt
// the image. Flushes stdout first. Throws std::runtime_error if the descriptors cannot be
// duplicated.
void reserve_standard_output();

}  // namespace lambert
