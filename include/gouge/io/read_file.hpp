#pragma once
// The whole content of a file, for the readers of problem files and checkpoints.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "gouge/core/error.hpp"

namespace gouge {

/// The bytes of `path`; throws gouge::Error "cannot open PATH" when it cannot be read.
inline std::string read_file(const std::filesystem::path& path) {
    std::ifstream f(path, std::ios::binary);
    require(static_cast<bool>(f), "cannot open " + path.string());
    std::ostringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

}  // namespace gouge
