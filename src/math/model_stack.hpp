// ModelStack: the lecture's matrix stack, in double precision.
//
// Contract (the lecture's OpenGL order): every transform call post-multiplies the top,
// top = top * T, so the call made last is the first applied to a vertex:
//     stack.translate(t); stack.scale(s);   // vertex v -> T * S * v
// push() duplicates the top; pop() restores the matrix saved by the matching push() exactly
// (a copy, no arithmetic). pop() on a stack with no saved matrix throws StackUnderflow.
// The normal matrix of the top (inverse transpose of its upper-left 3x3, computed without
// division, see normal_matrix.hpp) comes from normal().
#pragma once

#include <cstddef>
#include <stdexcept>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "math/normal_matrix.hpp"

namespace lambert {

class StackUnderflow : public std::logic_error {
public:
    StackUnderflow() : std::logic_error("ModelStack::pop() on an empty stack (more pops than pushes)") {}
};

class ModelStack {
public:
    ModelStack();  // one identity matrix, depth 0

    void push();
    void pop();  // throws StackUnderflow when depth() == 0
    void load_identity();

    void translate(const glm::dvec3& t);
    void rotate(double angle_radians, const glm::dvec3& axis);  // right-handed; axis need not be unit
    void scale(const glm::dvec3& s);
    void multiply(const glm::dmat4& m);

    const glm::dmat4& top() const { return stack_.back(); }
    NormalMatrix normal() const { return normal_matrix(glm::dmat3(top())); }
    std::size_t depth() const { return stack_.size() - 1; }  // number of pushes not yet popped

private:
    std::vector<glm::dmat4> stack_;
};

}  // namespace lambert
