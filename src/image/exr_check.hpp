// What lambert checks of an untrusted OpenEXR file before Debian's OpenEXR library reads it. The
// library allocates what a file states before it checks the statement against the file's size
// (an attribute's size, a header's defaults and tables, a chunk's size): each took seconds and
// gigabytes of page faults in the fuzz build (tests/data/fuzz-regressions/README.md). So the file
// is walked here first, from the OpenEXR file layout:
//   - magic and version; a single-part scan-line image (tiled, multi-part and deep files are
//     refused: lambert and most renderers write scan lines);
//   - the header: every attribute's size within the bytes after it and equal to what the library
//     parses of its value (it reads on from where its parse stops; types that allocate what they
//     state are checked or refused); the eight attributes the format requires, of their types; full-resolution channels (sampling 1) of a known pixel
//     type, at most 64; the data window within `max_pixels`;
//   - the line offset table: every chunk within the file, its y the block's, its data no larger
//     than the block's uncompressed size (what the library allocates for it).
#pragma once

#include <cstdint>
#include <span>

namespace lambert {

// Throws std::runtime_error with the reason.
void check_exr_file(std::span<const uint8_t> bytes, uint64_t max_pixels);

}  // namespace lambert
