#pragma once
// What every benchmark's command line shares: the commit and the machine that
// its CSV rows carry, the --header flag, and the parse that turns a bad option
// into a one-line error and exit status 2.
#include <iostream>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "gouge/io/command_line.hpp"

namespace gouge::bench {

/// Where a result was measured, for the CSV rows.
struct Provenance {
    std::string commit = "unknown";   ///< the commit measured
    std::string machine = "unknown";  ///< the machine measured on
    bool header = false;              ///< print the CSV header first
};

/// Adds --commit, --machine and --header to `cli`.
inline CommandLine& add_provenance(CommandLine& cli, Provenance& p) {
    return cli.option("commit", p.commit, "commit measured (for the CSV)")
        .option("machine", p.machine, "machine measured on (for the CSV)")
        .flag("header", p.header, "print the CSV header first");
}

/// Parses the command line: nothing to go on, or the exit status to return
/// at once (0 after --help, 2 after a bad option, with its one-line error).
inline std::optional<int> parse_or_exit(CommandLine& cli, int argc, char** argv, const char* program) {
    try {
        if (!cli.parse(argc, argv, std::cout)) return 0;
    } catch (const std::exception& e) {
        fmt::print(stderr, "{}: error: {}\n", program, e.what());
        return 2;
    }
    return std::nullopt;
}

}  // namespace gouge::bench
