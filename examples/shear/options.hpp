#pragma once
// gouge-shear's options and the small helpers of its console output.
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "gouge/analysis/force_pdf.hpp"
#include "gouge/scene/run_guard.hpp"
#include "gouge/scene/shear_cell.hpp"
#include "common/cli.hpp"
#include "common/polygon_sides.hpp"

namespace gouge_shear {

struct Options {
    gouge::ShearCellSettings cell;
    double mu_s = 0.4, mu_r = 0.0;
    int threads = 1;
    std::string shape = "disk";
    std::string cell_kind = "walls";
    int sides = 6;
    long vtk_every = 0;
    std::vector<long> fc2d_at;  // shear steps whose pair problem is written in Siconos's fc2d format
    long checkpoint_every = 2000;
    long stop_after_steps = 0;
    bool resume = false;
    gouge::GuardSettings guard;
    gouge::ForcePdfFitSettings pdf;
    double overlap_per_step = 0.0;  // --overlap-per-step; left out: the shape's default (finish_options)
    double bulk_margin = 3.0;  // d: the bulk window leaves out this much along each wall
    int profile_classes = 0;   // height classes of profiles.csv; 0: about one per d
    std::string out = "gouge-shear-out";
    bool quiet = false;
    std::string config_toml;  // the effective options, written to --out as config.toml
};

inline std::string duration(double s) {
    if (s < 120) return fmt::format("{:.0f}s", s);
    const long whole = std::lround(s);  // rounded once: never "3m60s"
    return fmt::format("{}m{:02d}s", whole / 60, static_cast<int>(whole % 60));
}

template <class S>
std::string shape_name() {
    if constexpr (std::is_same_v<S, gouge::Disk>)
        return "disks";
    else
        return fmt::format("{}-gons", S::sides);
}


// The polygon side counts gouge-shear is built for: a runtime n_s dispatches
// once, in main, to a fully typed simulation.
#define POLYGON_SIDES GOUGE_POLYGON_SIDES

inline bool polygon_sides_supported(int n) {
    for (int k : {POLYGON_SIDES})
        if (k == n) return true;
    return false;
}

/// Declares gouge-shear's options on `app`, bound to `o`.
inline void declare_options(CLI::App& app, Options& o) {
    using gouge_cli::in_range;
    using gouge_cli::number;
    auto& c = o.cell;
    number(app, "particles", c.particles, "number of disks", 2, 10000000);
    number(app, "mu-s", o.mu_s, "sliding friction coefficient", 0.0, 1e6);
    number(app, "mu-r", o.mu_r, "rolling friction coefficient (0: Coulomb law, no rolling unknown)", 0.0, 1e6);
    number(app, "dmin", c.d_min, "smallest diameter / d", 1e-6, 1e6);
    number(app, "dmax", c.d_max, "largest diameter / d", 1e-6, 1e6);
    number(app, "width", c.width, "cell width L / d (0: square cell)", 0.0, 1e7);
    number(app, "pressure", c.pressure, "confining stress sigma_n", 1e-12, 1e12);
    number(app, "inertial-number", c.inertial_number, "target inertial number I", 1e-9, 1.0);
    number(app, "strain", c.strain, "total shear strain", 1e-9, 1e3);
    number(app, "strain-per-step", c.strain_per_step, "strain increment per step (sets dt when --dt is 0)", 1e-12, 0.1);
    number(app, "dt", c.dt, "time step (0: from --strain-per-step)", 0.0, 1e6);
    number(app, "theta", c.theta, "theta of the Moreau-Jean scheme", 0.5, 1.0);
    number(app, "alert", c.alert, "alert distance / d", 0.0, 1.0);
    number(app, "alert-sweep", c.alert_sweep,
           "k: each pair's alert grows by k h times a bound on the relative speed of its points, so that contacts "
           "that can close within the step are found (0: the fixed --alert; docs/method.md)",
           0.0, 100.0);
    number(app, "redetect", c.redetect,
           "after the solve, detect again with the swept alert of the solved velocities and solve again if that "
           "adds contacts, at most this many times a step (needs --alert-sweep > 0; 0 with --alert-sweep 0; "
           "docs/method.md)",
           0, 16);
    number(app, "tol", c.tolerance, "NLGS tolerance (quad norm)", 1e-14, 1.0);
    number(app, "max-iter", c.max_iterations, "NLGS iteration cap", 1, 100000000);
    app.add_flag("--conjugate-gradient", c.conjugate_gradient,
                 "NNCG-accelerated NLGS (Silcowitz et al. 2010; serial, contact order; docs/performance.md)");
    number(app, "relaxation", c.relaxation,
           "omega of the relaxed NLGS update Pi_K(R_old + omega (R_GS - R_old)) of the shear (docs/method.md)",
           1e-3, 1.999);
    number(app, "max-strips", c.max_strips,
           "at most this many strips of the NLGS sweep, a multiple of 4 (fewer strips, fewer boundaries; the "
           "trajectory depends on it, not on --threads)", 4, 64);
    number(app, "skip-open", c.skip_open,
           "skip an open contact (R = 0) for 1, 2, 4, ... intervals of 4 sweeps, at most about this many sweeps "
           "(rounded up to a multiple of 4; 0: never; docs/method.md)",
           0, 4096);
    number(app, "check-every", c.check_every,
           "test the NLGS tolerance on the last two sweeps of every this many, one of each direction (the norms "
           "are summed on those only; 1 or 2: every sweep; ignored by --conjugate-gradient; docs/method.md)",
           1, 64);
    number(app, "overlap-per-step", o.overlap_per_step,
           "epsilon: the NLGS also sweeps until no contact's own update raises its normal velocity by epsilon d / h "
           "or more, a bound per contact on the overlap a step adds (0: off; docs/method.md)", 0.0, 1.0)
        ->default_str(fmt::format("{} for polygons, 0 for disks", gouge::polygon_overlap_per_step));
    number(app, "wall-mass", c.wall_mass, "mass of the top wall, or of the Lees-Edwards cell's height (0: rho L d)", 0.0, 1e12);
    number(app, "seed", c.seed, "random seed", 0, 9.2e18);
    number(app, "threads", o.threads, "OpenMP threads of the NLGS strip sweep (any count gives the same trajectory)", 1, 64);
    app.add_option("--shape", o.shape, "particle shape")->check(CLI::IsMember({"disk", "polygon"}));
    app.add_option("--cell", o.cell_kind, "the cell: rough walls (the study's), or wall-free Lees-Edwards")->check(CLI::IsMember({"walls", "lees-edwards"}));
    number(app, "sides", o.sides, "sides of the polygons: 3-8, 10, 12, 15, 20, 30 or 60", 3, 60);
    app.add_option("--out", o.out, "output directory");
    number(app, "max-overlap", o.guard.max_overlap, "stop when an overlap exceeds this (in d; 0: never)", 0.0, 1e6);
    number(app, "max-unconverged-steps", o.guard.max_unconverged_steps, "stop after this many consecutive steps at the iteration cap (0: never)", 0, 1000000000);
    number(app, "escape-margin", o.guard.escape_margin, "stop when a centre is this far beyond a wall (in d; 0: never)", 0.0, 1e6);
    number(app, "checkpoint-every", o.checkpoint_every, "write checkpoint.bin every K steps (and on SIGINT/SIGTERM; 0: only then)", 0, 1000000000);
    number(app, "stop-after-steps", o.stop_after_steps, "stop as if interrupted after K shear steps (tests of --resume; 0: never)", 0, 1000000000);
    app.add_flag("--resume", o.resume, "continue the run whose checkpoint.bin is in --out (same options)")
        ->configurable(false);  // not in config.toml: a repeated run starts afresh
    number(app, "vtk-every", o.vtk_every, "write VTK snapshots every K steps (0: none)", 0, 1000000000);
    app.add_option("--fc2d-at", o.fc2d_at, "write the pair contacts' problem of these shear steps (K[,K...]) as "
                   "Siconos fc2d files fc2d_step_K.dat (Coulomb law only)")
        ->delimiter(',')
        ->check(in_range(1, 1e9))
        ->default_str("")
        ->run_callback_for_default(false);  // none by default, and none in config.toml
    number(app, "bulk-margin", o.bulk_margin, "bulk window: leave out the layers within this distance of each wall (in d)", 0.0, 1e6);
    number(app, "profile-classes", o.profile_classes, "height classes of profiles.csv (0: about one per d)", 0, 100000);
    number(app, "pdf-alpha-from", o.pdf.alpha_from, "force PDF: power-law fit range start (f/<f>)", 1e-6, 1.0);
    number(app, "pdf-alpha-to", o.pdf.alpha_to, "force PDF: power-law fit range end", 1e-6, 1.0);
    number(app, "pdf-beta-from", o.pdf.beta_from, "force PDF: exponential fit range start", 0.0, 100.0);
    number(app, "pdf-beta-to", o.pdf.beta_to, "force PDF: exponential fit range end", 0.0, 100.0);
    number(app, "overlap-correction", c.overlap_correction, "beta in [0, 1]: overlaps enter the gap term as beta g/h (0: left alone; 1: g/h, removed in one step)", 0.0, 1.0);
    app.add_flag("--quiet", o.quiet, "no progress lines");
}

/// After parsing: the options that contradict each other (UsageError), the
/// settings derived from the options, and the cell's own checks (gouge::Error).
inline void finish_options(CLI::App& app, Options& o) {
    using gouge_cli::UsageError;
    auto& c = o.cell;
    c.threads = o.threads;
    c.lees_edwards = o.cell_kind == "lees-edwards";
    if (c.d_min > c.d_max) throw UsageError("--dmin (" + fmt::format("{}", c.d_min) +
                                                   ") must not exceed --dmax (" + fmt::format("{}", c.d_max) + ")");
    if (o.out.empty()) throw UsageError("--out: the output directory must not be empty");
    if (o.shape == "polygon" && !polygon_sides_supported(o.sides))
        throw UsageError(fmt::format("--sides: {} is not supported (3-8, 10, 12, 15, 20, 30 or 60)", o.sides));
    if (o.shape == "polygon" && o.mu_r > 0.0)
        throw UsageError("--mu-r: rolling friction is for disks; polygons resist rolling by their shape");
    if (o.pdf.alpha_from >= o.pdf.alpha_to)
        throw UsageError("--pdf-alpha-from must be below --pdf-alpha-to");
    if (o.pdf.beta_from >= o.pdf.beta_to) throw UsageError("--pdf-beta-from must be below --pdf-beta-to");
    if (app.count("--sides") > 0 && o.shape != "polygon") throw UsageError("--sides needs --shape polygon");
    if (o.profile_classes != 0 && o.profile_classes < 3)
        throw UsageError(fmt::format("--profile-classes: {} is too few (0: automatic, or at least 3)",
                                            o.profile_classes));
    if (c.max_strips % 4 != 0) throw UsageError(fmt::format("--max-strips: {} is not a multiple of 4", c.max_strips));
    if (c.conjugate_gradient && o.threads > 1)
        throw UsageError(fmt::format("--threads {}: --conjugate-gradient solves on one thread; run it with --threads 1",
                                     o.threads));
    if (!o.fc2d_at.empty()) {
        if (o.cell_kind == "lees-edwards")
            throw UsageError("--fc2d-at: the Lees-Edwards cell's contacts across its boundary involve the "
                                    "cell's height, which an fc2d problem cannot hold; use it with --cell walls");
        if (o.mu_r > 0.0)
            throw UsageError("--fc2d-at: fc2d problems have no rolling unknown; use it with --mu-r 0");
    }
    // with the fixed alert there is nothing to redetect with: --alert-sweep 0 turns redetection off too,
    // unless --redetect asks for it
    if (c.alert_sweep == 0.0 && c.redetect > 0) {
        if (app.count("--redetect") > 0)
            throw UsageError("--redetect needs a swept alert (--alert-sweep > 0); with --alert-sweep 0, give "
                             "--redetect 0 or leave it out (here and in --config's file)");
        c.redetect = 0;
        app.get_option("--redetect")->default_str("0");  // and config.toml says so
    }
    if (app.count("--overlap-per-step") == 0) {  // the shape's default, and config.toml says which
        o.overlap_per_step = gouge::default_overlap_per_step(o.shape == "polygon");
        app.get_option("--overlap-per-step")->default_str(fmt::format("{}", o.overlap_per_step));
    }
    c.overlap_per_step = o.overlap_per_step;
    c.validate();
    // config.toml holds what this run used, and nothing that a rerun from it would refuse
    if (o.shape != "polygon") app.get_option("--sides")->configurable(false);
    o.config_toml = gouge_cli::config_text(app);
}

}  // namespace gouge_shear
