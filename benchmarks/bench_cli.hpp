#pragma once
// What every benchmark's command line shares: the commit and the machine that
// its CSV rows carry and the --header flag, on CLI11 with the programs'
// conventions (examples/common/cli.hpp: a bad option is one line and exit 2).
#include <string>

#include <CLI/CLI.hpp>

#include "common/cli.hpp"

namespace gouge::bench {

/// Where a result was measured, for the CSV rows.
struct Provenance {
    std::string commit = "unknown";   ///< the commit measured
    std::string machine = "unknown";  ///< the machine measured on
    bool header = false;              ///< print the CSV header first
};

/// Adds --commit, --machine and --header to `app`.
inline void add_provenance(CLI::App& app, Provenance& p) {
    app.add_option("--commit", p.commit, "commit measured (for the CSV)");
    app.add_option("--machine", p.machine, "machine measured on (for the CSV)");
    app.add_flag("--header", p.header, "print the CSV header first");
}

}  // namespace gouge::bench
