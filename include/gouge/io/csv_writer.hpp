#pragma once
// A CSV time series: a header line and rows of numbers, kept in memory and
// written to disk whole and atomically (write, then rename) every
// `flush_rows` rows and on flush(), so that a run killed at any moment leaves
// either the previous complete file or the new one, never a truncated line.
// text() and restore() carry its content through a checkpoint.
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "gouge/core/error.hpp"
#include "gouge/io/atomic_file.hpp"

namespace gouge {

/// Rows of numbers under a fixed header, written atomically.
class CsvWriter {
public:
    /// A table for `path` with the header `columns`; writes the header at once.
    CsvWriter(std::filesystem::path path, std::vector<std::string> columns, int flush_rows = 100)
        : path_(std::move(path)), columns_(std::move(columns)), flush_rows_(flush_rows) {
        for (std::size_t k = 0; k < columns_.size(); ++k) {
            if (k) text_ += ',';
            text_ += columns_[k];
        }
        text_ += '\n';
        flush();
    }
    /// Appends one row; it must have one value per column.
    void row(const std::vector<double>& values) {
        require(values.size() == columns_.size(), "CsvWriter: row size differs from the header");
        for (std::size_t k = 0; k < values.size(); ++k) {
            if (k) text_ += ',';
            text_ += fmt::format("{:.10g}", values[k]);
        }
        text_ += '\n';
        if (++pending_ >= flush_rows_) flush();
    }
    /// Writes the whole table to its file (atomically).
    void flush() {
        write_file_atomically(path_, text_);
        pending_ = 0;
    }
    /// The table as text (header included).
    [[nodiscard]] const std::string& text() const { return text_; }
    /// Replaces the table by `text` (from text()), and writes it.
    void restore(std::string text) {
        text_ = std::move(text);
        flush();
    }

private:
    std::filesystem::path path_;
    std::vector<std::string> columns_;
    std::string text_;
    int flush_rows_ = 100, pending_ = 0;
};

}  // namespace gouge
