#include "render/output_name.hpp"

#include <algorithm>

namespace lambert {
namespace {

std::string option_text(const std::string& pattern) { return "-o '" + pattern + "'"; }

std::string padded(uint32_t value, std::size_t width) {
    std::string digits = std::to_string(value);
    if (digits.size() < width) digits.insert(0, width - digits.size(), '0');
    return digits;
}

}  // namespace

OutputName::OutputName(std::string pattern) : pattern_(std::move(pattern)) {
    templated_ = pattern_.find_first_of("{}") != std::string::npos;
    if (!templated_) return;
    std::string text;
    auto flush_text = [&] {
        if (!text.empty()) parts_.push_back({Kind::text, std::move(text), 0});
        text.clear();
    };
    for (std::size_t i = 0; i < pattern_.size(); ++i) {
        const char c = pattern_[i];
        if (c == '}') {
            if (i + 1 < pattern_.size() && pattern_[i + 1] == '}') {
                text += '}';
                ++i;
                continue;
            }
            throw OutputNameError(option_text(pattern_) + ": '}' at byte " + std::to_string(i) +
                                  " closes no field (write '}}' for a literal brace)");
        }
        if (c != '{') {
            text += c;
            continue;
        }
        if (i + 1 < pattern_.size() && pattern_[i + 1] == '{') {
            text += '{';
            ++i;
            continue;
        }
        const std::size_t close = pattern_.find('}', i + 1);
        const std::size_t reopen = pattern_.find('{', i + 1);
        if (close == std::string::npos || reopen < close)
            throw OutputNameError(option_text(pattern_) + ": '{' at byte " + std::to_string(i) +
                                  " is not closed (write '{{' for a literal brace)");
        const std::string field = pattern_.substr(i + 1, close - i - 1);
        const std::size_t colon = field.find(':');
        const std::string name = field.substr(0, colon);
        const std::string spec = colon == std::string::npos ? std::string() : field.substr(colon + 1);
        flush_text();
        if (name == "frame") {
            uint32_t width = 0;
            if (colon != std::string::npos) {
                // 0 then one digit: the zero-padded width, as in Python's and Blender's {frame:04}.
                if (spec.size() != 2 || spec[0] != '0' || spec[1] < '1' || spec[1] > '9')
                    throw OutputNameError(option_text(pattern_) + ": '{" + field +
                                          "}': the format of {frame} is 0 and a width from 1 to 9, as in {frame:04}");
                width = uint32_t(spec[1] - '0');
            }
            parts_.push_back({Kind::frame, {}, width});
        } else if (name == "model" && colon == std::string::npos) {
            parts_.push_back({Kind::model, {}, 0});
        } else if (name == "model") {
            throw OutputNameError(option_text(pattern_) + ": '{" + field + "}': {model} takes no format");
        } else {
            throw OutputNameError(option_text(pattern_) + ": unknown field '{" + field +
                                  "}' (the fields are {frame}, {frame:0W} and {model}; '{{' and '}}' are literal braces)");
        }
        i = close;
    }
    flush_text();
}

bool OutputName::has_frame() const {
    return std::any_of(parts_.begin(), parts_.end(), [](const Part& p) { return p.kind == Kind::frame; });
}

bool OutputName::has_model() const {
    return std::any_of(parts_.begin(), parts_.end(), [](const Part& p) { return p.kind == Kind::model; });
}

std::filesystem::path OutputName::path(uint32_t frame, uint32_t frames, std::string_view model) const {
    if (!templated_) {
        if (frames <= 1) return pattern_;
        // lambert's original rule: STEM-NNNN.EXT, the digits of the capture's last frame number.
        const std::size_t digits = std::max<std::size_t>(4, std::to_string(frames - 1).size());
        std::filesystem::path p = pattern_;
        const std::string ext = p.has_extension() ? p.extension().string() : ".png";
        p.replace_filename(p.stem().string() + "-" + padded(frame, digits) + ext);
        return p;
    }
    std::string out;
    for (const Part& part : parts_) {
        switch (part.kind) {
        case Kind::text: out += part.text; break;
        case Kind::frame: out += padded(frame, part.width); break;
        case Kind::model: out += model; break;
        }
    }
    return out;
}

void OutputName::check_frames(uint32_t frames) const {
    if (frames > 1 && templated_ && !has_frame())
        throw OutputNameError(option_text(pattern_) + ": a capture of " + std::to_string(frames) +
                              " frames needs {frame} in the template, or every frame would overwrite one file");
}

std::string model_stem(std::string_view scene) { return std::filesystem::path(scene).stem().string(); }

}  // namespace lambert
