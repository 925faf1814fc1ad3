#pragma once
// Whole-file outputs are written to "<name>.tmp" and renamed over <name>, so
// that a run killed at any moment never leaves a truncated file behind.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "gouge/core/error.hpp"

namespace gouge {

/// Writes `content` to `path` atomically (write, flush, rename).
inline void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
    const std::filesystem::path tmp = path.string() + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        require(static_cast<bool>(out), "cannot write " + tmp.string());
        out << content;
        out.flush();
        require(static_cast<bool>(out), "writing " + tmp.string() + " failed (disk full?)");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    require(!ec, "cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
}

}  // namespace gouge
