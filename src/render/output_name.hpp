// The names of the files `lambert render` writes: one rule for a single frame, a capture of N
// frames, a frame range or shard of one, and a batch of several inputs (docs/cli.md#output-names).
//
// A template is the -o path with fields in braces:
//   {frame}      the absolute frame number of the turntable (0 .. N-1), in decimal
//   {frame:0W}   the same, zero-padded to at least W digits (W from 1 to 9): turn-{frame:04}.png
//   {model}      the file stem of the input (".../Suzanne.gltf" -> "Suzanne"; built-in scenes:
//                their name, "default")
//   {{ and }}    a literal brace
// Any other field, a lone brace, or a bad width is refused (OutputNameError, a usage error).
// A pattern without any brace keeps lambert's original rule: a capture of N > 1 frames writes
// STEM-NNNN.EXT beside it (at least four digits, more when N - 1 needs them; .png when the
// pattern has no extension), a single frame (N = 1) is written to the path as given.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace lambert {

// A template that cannot be used; what() names the template and the reason.
class OutputNameError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

class OutputName {
public:
    // Parses the template; throws OutputNameError for an unknown field, an unbalanced brace or a
    // bad {frame:...} format. Implicit, so that a plain path can be passed where a name is.
    OutputName(std::string pattern);  // NOLINT(google-explicit-constructor)
    OutputName(const char* pattern) : OutputName(std::string(pattern)) {}  // NOLINT
    OutputName(const std::filesystem::path& pattern) : OutputName(pattern.string()) {}  // NOLINT

    const std::string& pattern() const { return pattern_; }
    bool templated() const { return templated_; }  // the pattern has a brace: the template rule applies
    bool has_frame() const;
    bool has_model() const;

    // The file of absolute frame `frame` of a capture of `frames` frames (1: a single render)
    // of the input whose stem is `model`.
    std::filesystem::path path(uint32_t frame, uint32_t frames, std::string_view model = {}) const;

    // Throws OutputNameError when a capture of `frames` frames would give two of its frames the
    // same file: a template with more than one frame and no {frame}.
    void check_frames(uint32_t frames) const;

private:
    enum class Kind { text, frame, model };
    struct Part {
        Kind kind = Kind::text;
        std::string text;    // Kind::text
        uint32_t width = 0;  // Kind::frame: zero-padded to this many digits (0: no padding)
    };

    std::string pattern_;
    bool templated_ = false;
    std::vector<Part> parts_;
};

// The {model} field of a SCENE argument: the file stem of a path, or a built-in scene's name.
std::string model_stem(std::string_view scene);

}  // namespace lambert
