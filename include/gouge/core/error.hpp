#pragma once
// The one exception type gouge throws: a sentence that names the problem.
#include <stdexcept>
#include <string>

namespace gouge {

/// Thrown for invalid input, impossible scenes and diverging runs.
class Error : public std::runtime_error {
public:
    explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// Throws gouge::Error(message) unless condition holds.
inline void require(bool condition, const std::string& message) {
    if (!condition) throw Error(message);
}

}  // namespace gouge
