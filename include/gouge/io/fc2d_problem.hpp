#pragma once
// Reading and writing 2D frictional contact problems (solver/fc2d_problem.hpp)
// in the text format of Siconos's frictionContact_printInFile (format
// described in tests/data/siconos-fc2d/README.md).
//
// Dense (storage 0, values column-major), sparse-block (1, each block's
// values column-major) and CSparse-printed compressed-column (2) matrices are
// read, in Siconos's storage orders; gouge writes the sparse-block form. A malformed or
// truncated file is rejected with gouge::Error naming the file, the line and
// what was expected; nothing is read past the end.
#include <Eigen/Sparse>

#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "gouge/core/error.hpp"
#include "gouge/io/atomic_file.hpp"
#include "gouge/io/read_file.hpp"
#include "gouge/solver/fc2d_problem.hpp"

namespace gouge {


namespace detail {

// A cursor over the text of a problem file, with line numbers for messages.
class ProblemText {
public:
    ProblemText(std::string text, std::string name) : s_(std::move(text)), name_(std::move(name)) {}

    [[noreturn]] void fail(const std::string& what) const {
        throw Error(fmt::format("{}: line {}: {}", name_, line_, what));
    }
    void skip_space() {
        while (p_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[p_]))) {
            if (s_[p_] == '\n') ++line_;
            ++p_;
        }
    }
    std::string word(const char* what) {
        skip_space();
        if (p_ >= s_.size()) fail(fmt::format("the file ends where {} was expected", what));
        const std::size_t b = p_;
        while (p_ < s_.size() && !std::isspace(static_cast<unsigned char>(s_[p_]))) ++p_;
        return s_.substr(b, p_ - b);
    }
    double number(const char* what) {
        const std::string w = word(what);
        double x = 0.0;
        const auto r = std::from_chars(w.data(), w.data() + w.size(), x);
        if (r.ec != std::errc() || r.ptr != w.data() + w.size() || !std::isfinite(x))
            fail(fmt::format("'{}' is not a number ({} expected)", w, what));
        return x;
    }
    long integer(const char* what, long lo, long hi) {
        const std::string w = word(what);
        long x = 0;
        const auto r = std::from_chars(w.data(), w.data() + w.size(), x);
        if (r.ec != std::errc() || r.ptr != w.data() + w.size()) fail(fmt::format("'{}' is not an integer ({} expected)", w, what));
        if (x < lo || x > hi) fail(fmt::format("{} is {}, expected {}..{}", what, x, lo, hi));
        return x;
    }
    std::string rest_of_line() {
        const std::size_t b = p_;
        while (p_ < s_.size() && s_[p_] != '\n') ++p_;
        return s_.substr(b, p_ - b);
    }
    // "word" must be next, literally
    void expect(const std::string& w, const char* where) {
        const std::string got = word(where);
        if (got != w) fail(fmt::format("'{}' expected in {}, found '{}'", w, where, got));
    }
    [[nodiscard]] bool at_end() {
        skip_space();
        return p_ >= s_.size();
    }

private:
    std::string s_, name_;
    std::size_t p_ = 0;
    int line_ = 1;
};

}  // namespace detail

/// Parses a problem from its text; `name` is used in the messages.
inline Fc2dProblem parse_fc2d(std::string text, const std::string& name) {
    detail::ProblemText in(std::move(text), name);
    Fc2dProblem p;
    in.integer("the dimension (2)", 2, 2);
    p.contacts = static_cast<int>(in.integer("the number of contacts", 1, 50'000'000));
    const long n = 2L * p.contacts;
    p.storage = static_cast<int>(in.integer("the matrix storage type (0, 1 or 2)", 0, 2));
    const long rows = in.integer("the number of rows of W", n, n);
    in.integer("the number of columns of W", n, n);
    (void)rows;
    std::vector<Eigen::Triplet<double>> t;
    if (p.storage == 0) {
        in.integer("the number of rows of W again", n, n);
        in.integer("the number of columns of W again", n, n);
        require(n <= 20000, name + ": a dense W of more than 20000 rows is not read (use a sparse storage)");
        // Siconos stores a dense matrix column-major (entry (i, j) at i + j n) and
        // writes and reads it in that order (NM_write_in_file, NM_new_from_file in
        // numerics/src/linalg/NumericsMatrix.c); its line breaks are cosmetic, so a
        // printed "line" is a column of W
        for (long j = 0; j < n; ++j)
            for (long i = 0; i < n; ++i) {
                const double x = in.number("an entry of the dense W");
                if (x != 0.0) t.emplace_back(static_cast<int>(i), static_cast<int>(j), x);
            }
    } else if (p.storage == 1) {
        const long blocks = in.integer("the number of blocks", 1, n * n);
        const long brows = in.integer("the number of block rows", 1, n);
        const long bcols = in.integer("the number of block columns", 1, n);
        std::vector<long> rsum(brows + 1, 0), csum(bcols + 1, 0);
        for (long k = 1; k <= brows; ++k) rsum[k] = in.integer("a cumulative block-row size", rsum[k - 1] + 1, n);
        for (long k = 1; k <= bcols; ++k) csum[k] = in.integer("a cumulative block-column size", csum[k - 1] + 1, n);
        if (rsum[brows] != n || csum[bcols] != n) in.fail("the block sizes do not add up to 2 nc");
        const long filled1 = in.integer("filled1 (row pointers)", brows + 1, brows + 1);
        const long filled2 = in.integer("filled2 (blocks)", blocks, blocks);
        std::vector<long> rowptr(filled1), col(filled2);
        for (long k = 0; k < filled1; ++k)
            rowptr[k] = in.integer("a block-row pointer", k == 0 ? 0 : rowptr[k - 1], blocks);
        if (rowptr[0] != 0 || rowptr[filled1 - 1] != blocks) in.fail("the block-row pointers do not span the blocks");
        for (long k = 0; k < filled2; ++k) col[k] = in.integer("a block-column index", 0, bcols - 1);
        for (long bi = 0; bi < brows; ++bi)
            for (long k = rowptr[bi]; k < rowptr[bi + 1]; ++k) {
                in.integer("the block number", k, k);
                const long r0 = rsum[bi], nr = rsum[bi + 1] - rsum[bi];
                const long c0 = csum[col[k]], nc = csum[col[k] + 1] - csum[col[k]];
                for (long c = 0; c < nc; ++c)  // column-major within a block
                    for (long r = 0; r < nr; ++r) {
                        const double x = in.number("an entry of a block");
                        if (x != 0.0) t.emplace_back(static_cast<int>(r0 + r), static_cast<int>(c0 + c), x);
                    }
            }
    } else {
        in.integer("the sparse-storage origin code", 0, 10);
        in.expect("CSparse", "the CSparse header");
        in.rest_of_line();
        const std::string dims = in.word("the CSparse sizes");
        if (dims != fmt::format("{}-by-{},", n, n)) in.fail(fmt::format("'{}-by-{},' expected, found '{}'", n, n, dims));
        in.expect("nzmax:", "the CSparse sizes");
        in.integer("nzmax", 0, n * n);
        in.expect("nnz:", "the CSparse sizes");
        std::string nnz_word = in.word("nnz");
        if (!nnz_word.empty() && nnz_word.back() == ',') nnz_word.pop_back();
        long nnz = -1;
        const auto nr = std::from_chars(nnz_word.data(), nnz_word.data() + nnz_word.size(), nnz);
        if (nr.ec != std::errc() || nr.ptr != nnz_word.data() + nnz_word.size() || nnz < 0 || nnz > n * n)
            in.fail(fmt::format("'{}' is not a valid nnz", nnz_word));
        in.rest_of_line();
        long next = 0;
        for (long j = 0; j < n; ++j) {
            in.expect("col", "a column header");
            in.integer("the column number", j, j);
            in.expect(":", "a column header");
            in.expect("locations", "a column header");
            const long a = in.integer("the first location", next, nnz);
            in.expect("to", "a column header");
            const long b = in.integer("the last location", a - 1, nnz - 1);
            for (long k = a; k <= b; ++k) {
                const long i = in.integer("a row index", 0, n - 1);
                in.expect(":", "an entry");
                const double x = in.number("an entry value");
                t.emplace_back(static_cast<int>(i), static_cast<int>(j), x);
            }
            next = b + 1;
        }
        if (next != nnz) in.fail(fmt::format("the columns hold {} entries, nnz says {}", next, nnz));
    }
    p.W.resize(static_cast<int>(n), static_cast<int>(n));
    p.W.setFromTriplets(t.begin(), t.end());
    p.q.resize(n);
    for (long k = 0; k < n; ++k) p.q[k] = in.number("an entry of q");
    p.mu.resize(p.contacts);
    for (int k = 0; k < p.contacts; ++k) {
        p.mu[k] = in.number("a friction coefficient");
        if (p.mu[k] < 0.0) in.fail("a friction coefficient is negative");
    }
    if (!in.at_end()) in.integer("the trailing integer or nothing", -1000000000, 1000000000);
    if (!in.at_end()) in.fail("unexpected text after the problem");
    return p;
}

/// Reads a problem file; throws gouge::Error naming the file and the problem.
inline Fc2dProblem read_fc2d(const std::filesystem::path& path) {
    return parse_fc2d(read_file(path), path.string());
}

/// The problem in the sparse-block text format (2×2 blocks), as Siconos reads it.
inline std::string format_fc2d(const Fc2dProblem& p) {
    const int nc = p.contacts;
    // nonzero 2×2 blocks, row by row
    std::vector<std::vector<int>> cols(nc);
    for (int r = 0; r < p.W.outerSize(); ++r)
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(p.W, r); it; ++it)
            if (it.value() != 0.0) cols[r / 2].push_back(static_cast<int>(it.col() / 2));
    long blocks = 0;
    for (auto& c : cols) {
        std::sort(c.begin(), c.end());
        c.erase(std::unique(c.begin(), c.end()), c.end());
        blocks += static_cast<long>(c.size());
    }
    std::string s = fmt::format("2\n{}\n1\n{}\n{}\n{}\n{}\n{}\n", nc, 2 * nc, 2 * nc, blocks, nc, nc);
    for (int pass = 0; pass < 2; ++pass) {
        for (int k = 1; k <= nc; ++k) s += fmt::format("{}\t", 2 * k);
        s += "\n";
    }
    s += fmt::format("{}\n{}\n", nc + 1, blocks);
    long acc = 0;
    s += "0\t";
    for (int k = 0; k < nc; ++k) s += fmt::format("{}\t", acc += static_cast<long>(cols[k].size()));
    s += "\n";
    for (int k = 0; k < nc; ++k)
        for (int c : cols[k]) s += fmt::format("{}\t", c);
    s += "\n";
    long b = 0;
    for (int k = 0; k < nc; ++k)
        for (int c : cols[k]) {
            s += fmt::format("{}\n", b++);
            for (int jc = 0; jc < 2; ++jc)
                for (int ir = 0; ir < 2; ++ir) s += fmt::format("{:.17g}\n", p.W.coeff(2 * k + ir, 2 * c + jc));
        }
    for (int k = 0; k < 2 * nc; ++k) s += fmt::format("{:.17g} ", p.q[k]);
    s += "\n";
    for (int k = 0; k < nc; ++k) s += fmt::format("{:.17g} ", p.mu[k]);
    s += "\n";
    return s;
}

/// Writes a problem file atomically.
inline void write_fc2d(const Fc2dProblem& p, const std::filesystem::path& path) {
    write_file_atomically(path, format_fc2d(p));
}

}  // namespace gouge
