#include "scene/json_reader.hpp"

#include <algorithm>
#include <cmath>

namespace lambert {

void JsonReader::fail(std::string_view reason) const {
    // The path and the reason may hold keys and strings of the file: bounded like every quote.
    throw InputError(file_ + ": " + (path_.empty() ? std::string("top level") : quote_input(path_)) + ": " +
                     quote_input(reason, 2 * kMaxQuotedBytes));
}

std::string JsonReader::describe() const {
    switch (value_.type()) {
        case nlohmann::json::value_t::null: return "null";
        case nlohmann::json::value_t::object: return "an object";
        case nlohmann::json::value_t::array: return "an array";
        case nlohmann::json::value_t::string: {
            std::string s = value_.get_ref<const std::string&>();
            if (s.size() > 40) s = s.substr(0, 40) + "...";
            return "the string \"" + s + "\"";
        }
        case nlohmann::json::value_t::boolean: return value_.get<bool>() ? "true" : "false";
        default: return value_.dump();
    }
}

void JsonReader::require_object() const {
    if (!value_.is_object()) fail("must be an object, got " + describe());
}

void JsonReader::allow_keys(std::initializer_list<std::string_view> allowed) const {
    require_object();
    for (const auto& item : value_.items())
        if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end()) {
            std::string list;
            for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
            fail("unknown key \"" + item.key() + "\" (allowed: " + list + ")");
        }
}

bool JsonReader::has(std::string_view key) const {
    return value_.is_object() && value_.contains(key);
}

JsonReader JsonReader::at(std::string_view key) const {
    require_object();
    const auto it = value_.find(key);
    if (it == value_.end()) fail("missing required key \"" + std::string(key) + "\"");
    return JsonReader(*it, file_, path_.empty() ? std::string(key) : path_ + "." + std::string(key));
}

std::size_t JsonReader::array_size() const {
    if (!value_.is_array()) fail("must be an array, got " + describe());
    return value_.size();
}

JsonReader JsonReader::element(std::size_t i) const {
    if (i >= array_size()) fail("index " + std::to_string(i) + " out of range");
    return JsonReader(value_[i], file_, path_ + "[" + std::to_string(i) + "]");
}

double JsonReader::number() const {
    if (!value_.is_number()) fail("must be a number, got " + describe());
    const double v = value_.get<double>();
    if (!std::isfinite(v)) fail("must be a finite number, got " + value_.dump());
    return v;
}

double JsonReader::number_in(double lo, double hi) const {
    const double v = number();
    if (v < lo || v > hi) fail("must be in [" + nlohmann::json(lo).dump() + ", " +
                               nlohmann::json(hi).dump() + "], got " + value_.dump());
    return v;
}

uint32_t JsonReader::integer_in(uint32_t lo, uint32_t hi) const {
    if (!value_.is_number_integer()) fail("must be an integer, got " + describe());
    const auto v = value_.get<int64_t>();
    if (v < int64_t(lo) || v > int64_t(hi))
        fail("must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
    return static_cast<uint32_t>(v);
}

bool JsonReader::boolean() const {
    if (!value_.is_boolean()) fail("must be true or false, got " + describe());
    return value_.get<bool>();
}

std::string JsonReader::string() const {
    if (!value_.is_string()) fail("must be a string, got " + describe());
    return value_.get<std::string>();
}

glm::dvec3 JsonReader::vec3() const {
    if (!value_.is_array() || value_.size() != 3) fail("must be an array of 3 numbers, got " + describe());
    return {element(0).number(), element(1).number(), element(2).number()};
}

glm::dvec3 JsonReader::vec3_in(double lo, double hi) const {
    if (!value_.is_array() || value_.size() != 3) fail("must be an array of 3 numbers, got " + describe());
    return {element(0).number_in(lo, hi), element(1).number_in(lo, hi), element(2).number_in(lo, hi)};
}

}  // namespace lambert
