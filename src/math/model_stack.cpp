#include "math/model_stack.hpp"

#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace lambert {

ModelStack::ModelStack() : stack_{glm::dmat4(1.0)} {}

void ModelStack::push() { stack_.push_back(stack_.back()); }

void ModelStack::pop() {
    if (stack_.size() <= 1) throw StackUnderflow();
    stack_.pop_back();
}

void ModelStack::load_identity() { stack_.back() = glm::dmat4(1.0); }

void ModelStack::translate(const glm::dvec3& t) { stack_.back() = glm::translate(stack_.back(), t); }

void ModelStack::rotate(double angle_radians, const glm::dvec3& axis) {
    const double len = glm::length(axis);
    if (!(len > 0.0) || !std::isfinite(len))
        throw std::invalid_argument("ModelStack::rotate: the axis must be finite and non-zero");
    stack_.back() = glm::rotate(stack_.back(), angle_radians, axis / len);
}

void ModelStack::scale(const glm::dvec3& s) { stack_.back() = glm::scale(stack_.back(), s); }

void ModelStack::multiply(const glm::dmat4& m) { stack_.back() = stack_.back() * m; }

}  // namespace lambert
