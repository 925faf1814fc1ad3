#pragma once
// A minimal binary archive for checkpoints: a magic word, a format version,
// the payload, and an FNV-1a 64-bit checksum of the payload. Reading checks
// the magic, the version, the length of every field and the checksum, so a
// truncated or corrupted file is rejected with a message naming it instead of
// being half read. Values are stored in this machine's byte order (a
// checkpoint resumes on the machine and build that wrote it). The checksum
// is core/hash.hpp's FNV-1a.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "gouge/core/error.hpp"
#include "gouge/core/hash.hpp"
#include "gouge/io/atomic_file.hpp"
#include "gouge/io/read_file.hpp"

namespace gouge {

/// Writes fields into a byte string.
class ArchiveWriter {
public:
    template <class T>
        requires std::is_trivially_copyable_v<T>
    void put(const T& v) {
        const auto* p = reinterpret_cast<const char*>(&v);
        bytes_.append(p, sizeof(T));
    }
    template <class T>
        requires std::is_trivially_copyable_v<T>
    void put(const std::vector<T>& v) {
        put<std::uint64_t>(v.size());
        if (!v.empty()) bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    }
    void put(const std::string& s) {
        put<std::uint64_t>(s.size());
        bytes_ += s;
    }
    /// Writes magic, version, payload and checksum to `path` atomically.
    void save(const std::filesystem::path& path, std::uint64_t magic, std::uint32_t version) const {
        std::string file;
        file.append(reinterpret_cast<const char*>(&magic), 8);
        file.append(reinterpret_cast<const char*>(&version), 4);
        const std::uint64_t n = bytes_.size(), sum = fnv1a(bytes_.data(), bytes_.size());
        file.append(reinterpret_cast<const char*>(&n), 8);
        file += bytes_;
        file.append(reinterpret_cast<const char*>(&sum), 8);
        write_file_atomically(path, file);
    }

private:
    std::string bytes_;
};

/// Reads the fields an ArchiveWriter wrote, checking every length.
class ArchiveReader {
public:
    /// Opens `path`, checks magic, version, length and checksum.
    ArchiveReader(const std::filesystem::path& path, std::uint64_t magic, std::uint32_t version) : name_(path.string()) {
        const std::string file = read_file(path);
        require(file.size() >= 28, name_ + ": not a checkpoint (too short: " + std::to_string(file.size()) + " bytes)");
        std::uint64_t m = 0, n = 0, sum = 0;
        std::uint32_t v = 0;
        std::memcpy(&m, file.data(), 8);
        std::memcpy(&v, file.data() + 8, 4);
        std::memcpy(&n, file.data() + 12, 8);
        require(m == magic, name_ + ": not a checkpoint of this program (wrong magic number)");
        require(v == version, fmt::format("{}: checkpoint format {} where {} is expected", name_, v, version));
        require(n == file.size() - 28, fmt::format("{}: truncated or padded checkpoint ({} payload bytes announced, {} present)",
                                                   name_, n, file.size() - 28));
        bytes_ = file.substr(20, n);
        std::memcpy(&sum, file.data() + 20 + n, 8);
        require(sum == fnv1a(bytes_.data(), bytes_.size()), name_ + ": corrupted checkpoint (checksum mismatch)");
    }
    template <class T>
        requires std::is_trivially_copyable_v<T>
    void get(T& v) {
        need(sizeof(T));
        std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
    }
    template <class T>
        requires std::is_trivially_copyable_v<T>
    void get(std::vector<T>& v) {
        std::uint64_t n = 0;
        get(n);
        need(n * sizeof(T));
        v.resize(n);
        if (n) std::memcpy(v.data(), bytes_.data() + pos_, n * sizeof(T));
        pos_ += n * sizeof(T);
    }
    void get(std::string& s) {
        std::uint64_t n = 0;
        get(n);
        need(n);
        s = bytes_.substr(pos_, n);
        pos_ += n;
    }
    /// Throws unless every byte was read.
    void finish() const {
        require(pos_ == bytes_.size(), name_ + ": checkpoint has unread data (written by another version?)");
    }

private:
    void need(std::uint64_t n) const {
        require(n <= bytes_.size() - pos_, name_ + ": checkpoint ends inside a field (written by another version?)");
    }
    std::string name_, bytes_;
    std::size_t pos_ = 0;
};

}  // namespace gouge
