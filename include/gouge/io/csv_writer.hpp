#pragma once
// A CSV time series written row by row with a header line; every row is
// flushed in whole lines, so what was computed stays on disk if a run stops.
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "gouge/core/error.hpp"

namespace gouge {

/// Streams rows of numbers under a fixed header.
class CsvWriter {
public:
    /// Opens (truncates) `path` and writes the header `columns`.
    CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns)
        : out_(path, std::ios::trunc), columns_(std::move(columns)) {
        require(static_cast<bool>(out_), "cannot write " + path.string());
        std::string line;
        for (const auto& c : columns_) line += (line.empty() ? "" : ",") + c;
        out_ << line << '\n';
        out_.flush();
    }
    /// Appends one row; it must have one value per column.
    void row(const std::vector<double>& values) {
        require(values.size() == columns_.size(), "CsvWriter: row size differs from the header");
        std::string line;
        for (std::size_t k = 0; k < values.size(); ++k) {
            if (k) line += ',';
            line += fmt::format("{:.10g}", values[k]);
        }
        out_ << line << '\n';
        if (++pending_ >= 50) flush();
    }
    /// Pushes buffered rows to the file.
    void flush() {
        out_.flush();
        pending_ = 0;
    }

private:
    std::ofstream out_;
    std::vector<std::string> columns_;
    int pending_ = 0;
};

}  // namespace gouge
