// JsonReader: typed, strict access to a parsed JSON document that names the file and the JSON
// path of every problem ("scene.json: nodes[2].mesh.segments: must be an integer >= 3, got 2").
// Unknown keys are errors (a typo must not be ignored silently); numbers must be finite.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "scene/input_error.hpp"

namespace lambert {

class JsonReader {
public:
    JsonReader(const nlohmann::json& value, std::string file, std::string path = "")
        : value_(value), file_(std::move(file)), path_(std::move(path)) {}

    const nlohmann::json& value() const { return value_; }
    const std::string& path() const { return path_; }

    [[noreturn]] void fail(std::string_view reason) const;

    bool is_object() const { return value_.is_object(); }
    bool is_string() const { return value_.is_string(); }
    void require_object() const;
    // Fails on any key of this object not in `allowed`.
    void allow_keys(std::initializer_list<std::string_view> allowed) const;
    bool has(std::string_view key) const;
    JsonReader at(std::string_view key) const;  // fails when missing
    JsonReader element(std::size_t i) const;
    std::size_t array_size() const;  // fails unless an array

    double number() const;  // finite
    double number_in(double lo, double hi) const;
    uint32_t integer_in(uint32_t lo, uint32_t hi) const;
    bool boolean() const;
    std::string string() const;
    glm::dvec3 vec3() const;                              // [x, y, z], finite
    glm::dvec3 vec3_in(double lo, double hi) const;       // each component in [lo, hi]

    // Optional members with defaults.
    double number_or(std::string_view key, double fallback) const { return has(key) ? at(key).number() : fallback; }
    glm::dvec3 vec3_or(std::string_view key, glm::dvec3 fallback) const { return has(key) ? at(key).vec3() : fallback; }

private:
    std::string describe() const;  // "an array", "the string \"abc\"", ...
    const nlohmann::json& value_;
    std::string file_;
    std::string path_;
};

}  // namespace lambert
