// gouge-shear: a polydisperse disk packing sheared between rough walls at
// constant confining stress, periodic in x (the cell of Estrada et al. 2011).
// Writes config.toml (the effective options), summary.json, timeseries.csv,
// pdf.csv, profiles.csv, network.svg and network.png (and,
// with --fc2d-at, Siconos fc2d problems of chosen steps) to
// --out, and VTK snapshots to --out/vtk every --vtk-every steps.
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <algorithm>
#include <array>
#include <charconv>
#include <iostream>
#include <map>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "gouge/gouge.hpp"
#include "gouge/io/binary_archive.hpp"
#include "gouge/io/fc2d_problem.hpp"
#include "gouge/solver/fc2d_assembly.hpp"
#include "shear/options.hpp"
#include "shear/results.hpp"
#include "shear/run_state.hpp"
#include "shear/time_series.hpp"

namespace {

using namespace gouge_shear;

std::atomic<bool> stop_requested{false};
extern "C" void on_signal(int) { stop_requested = true; }

/// The effective options: `gouge-shear --config DIR/config.toml --out NEW` repeats the run.
void write_config(const std::filesystem::path& dir, const Options& o) {
    gouge::write_file_atomically(dir / "config.toml", o.config_toml);
}

template <class S, class Law>
int run(const Options& o, Law law) {
    namespace fs = std::filesystem;
    using clock = std::chrono::steady_clock;
    const fs::path dir(o.out);
    const fs::path checkpoint = dir / "checkpoint.bin";
    if (o.resume && !fs::exists(checkpoint)) {
        fmt::print(stderr, "gouge-shear: error: --resume: no checkpoint in {} (run without --resume to start afresh)\n",
                   dir.string());
        return 2;
    }
    // every check of the input comes before anything is written
    std::optional<gouge::ShearCell<S, Law>> made;
    try {
        made.emplace(o.cell, law);
    } catch (const gouge::Error& e) {  // settings that cannot make a cell
        fmt::print(stderr, "gouge-shear: error: {}\n", e.what());
        return 2;
    }
    gouge::ShearCell<S, Law>& cell = *made;
    const auto& s = cell.settings();
    {  // the bulk window must fit in the dense cell: checked before any work, with a dense solid fraction
        const double dense_height = cell.solid_fraction() * cell.thickness() / 0.86;
        if (!cell.lees_edwards() && 2.0 * o.bulk_margin >= 0.9 * dense_height) {
            fmt::print(stderr, "gouge-shear: error: --bulk-margin {} leaves no bulk window in a cell about {:.1f} d "
                       "high once compacted (it must be below {:.1f})\n", o.bulk_margin, dense_height,
                       0.45 * dense_height);
            return 2;
        }
    }
    fmt::print("gouge-shear {}: {} {}, d in [{}, {}] d (number mean {:.4f} d), L = {:.2f} d, mu_s = {}, mu_r = {}\n",
               gouge::version_string, s.particles, shape_name<S>(), s.d_min, s.d_max, cell.mean_diameter(), cell.width(),
               o.mu_s, o.mu_r);
    fmt::print("time step {:.4g}, shear rate {:.4g}, target I = {:.3g}, strain {}, tol {:.4g}, cap {}\n", cell.dt(),
               cell.shear_rate(), s.inertial_number, s.strain, s.tolerance, s.max_iterations);
    const auto t_start = clock::now();
    RunState st;
    const nlohmann::json fingerprint = trajectory_settings(o);
    if (o.resume) {
        try {
            gouge::ArchiveReader a(checkpoint, checkpoint_magic, checkpoint_version);
            std::string saved;
            a.get(saved);
            const auto then = nlohmann::json::parse(saved);
            for (const bool revisions : {false, true})  // the options first: they explain a revision's difference
                for (const auto& [key, value] : fingerprint.items()) {
                    if (is_library_revision(key) != revisions) continue;
                    const nlohmann::json was = then.contains(key) ? then[key] : value_before_the_option(key, then);
                    if (was == value) continue;
                    if (revisions)
                        throw gouge_cli::UsageError(fmt::format(
                            "--resume: the checkpoint's {} are of revision {}, this gouge-shear's of revision {}: its "
                            "trajectory would not continue (start the run again)", key, was.dump(), value.dump()));
                    throw gouge_cli::UsageError(fmt::format("--resume: the checkpoint was written with --{} {}, not {}", key,
                                                            was.is_null() ? "(unset)" : was.dump(), value.dump()));
                }
            for (const auto& [key, value] : then.items())  // an option this program does not know
                if (!fingerprint.contains(key))
                    throw gouge_cli::UsageError(fmt::format("--resume: the checkpoint was written with --{} {}, an option "
                                                            "this gouge-shear does not have", key, value.dump()));
            gouge::load_checkpoint(a, cell);
            st.load(a);
            a.finish();
        } catch (const std::exception& e) {  // options differ, or the file is broken
            const bool usage = dynamic_cast<const gouge_cli::UsageError*>(&e) != nullptr;
            fmt::print(stderr, "gouge-shear: error: {}{}\n", usage ? "" : "--resume: ", e.what());
            return 2;
        }
        fmt::print("resumed from {} at step {} (strain {:.4f})\n", checkpoint.string(), st.step, cell.strain());
    } else {
        st.compaction_steps = cell.compact(
            [&](int k, double H) {
                if (!o.quiet) fmt::print("  compacting: step {:6d}  thickness {:.3f}  nu {:.4f}\n", k, H, cell.solid_fraction());
                std::fflush(stdout);
            },
            [] { return !stop_requested; });
        if (stop_requested) {  // nothing is on disk yet: the output directory is made after the preparation
            fmt::print(stderr, "gouge-shear: interrupted during the compaction (step {}); nothing was written "
                       "(run the command again to start afresh)\n", st.compaction_steps);
            return 130;
        }
        fmt::print("compacted in {} steps ({}): nu = {:.4f}, H = {:.3f} d\n", st.compaction_steps,
                   cell.compacted() ? "at rest" : "step cap reached", cell.solid_fraction(), cell.thickness());
        if (!cell.compacted()) fmt::print("warning: the packing did not come to rest within the compaction cap\n");
        cell.start_shear();
    }
    if (!cell.lees_edwards() && 2.0 * o.bulk_margin >= 0.9 * cell.thickness()) {
        fmt::print(stderr, "gouge-shear: error: --bulk-margin {} leaves no bulk window in a cell {:.2f} d high "
                   "(it must be below {:.2f})\n", o.bulk_margin, cell.thickness(), 0.45 * cell.thickness());
        return 2;
    }
    fs::create_directories(dir);  // the first output, once every check has passed
    write_config(dir, o);
    const double dt = cell.dt();
    const long total_steps = static_cast<long>(std::ceil(s.strain / (cell.shear_rate() * dt)));
    const long sample_every = std::max(1L, total_steps / 4000);
    gouge::CsvWriter csv(dir / "timeseries.csv", time_series_columns());
    gouge::ForcePdf pdf, bulk_pdf;
    const int profile_classes =
        o.profile_classes > 0 ? o.profile_classes : std::max(8, static_cast<int>(std::lround(cell.thickness())));
    gouge::HeightProfiles profiles(profile_classes);
    std::optional<gouge::VtkSeries> vtk;
    if (o.vtk_every > 0) vtk.emplace(dir / "vtk");
    if (o.resume) {
        csv.restore(st.csv);
        pdf.restore(st.pdf);
        bulk_pdf.restore(st.bulk_pdf);
        profiles.restore(st.profiles);
        if (vtk) vtk->restore(st.vtk_times);
    }
    std::string status = "completed", message;
    const auto t_shear = clock::now();
    const long step_at_start = st.step;
    auto write_checkpoint = [&] {
        st.csv = csv.text();
        st.pdf = pdf.values();
        st.bulk_pdf = bulk_pdf.values();
        st.profiles = profiles.state();
        if (vtk) st.vtk_times = vtk->times();
        const double before = st.wall_seconds;
        st.wall_seconds += std::chrono::duration<double>(clock::now() - t_start).count();
        gouge::ArchiveWriter a;
        a.put(fingerprint.dump());
        gouge::save_checkpoint(a, cell);
        st.save(a);
        a.save(checkpoint, checkpoint_magic, checkpoint_version);
        st.wall_seconds = before;
    };
    // the run's observers, called after every step: solver statistics,
    // the recorded time series, snapshots, progress lines, checkpoints, failure checks
    auto solver_statistics = [&](const gouge::CellSample& c, const auto&) {
        const auto& r = c.report;
        ++st.step;
        st.step_seconds += r.seconds.total();
        const auto per_stage = r.seconds.values();
        for (std::size_t k = 0; k < st.stage.size(); ++k) st.stage[k] += per_stage[k];
        st.updates += r.solve.updates;
        st.converged += r.solve.converged;
        st.sum_iter += r.solve.iterations;
        st.sum_contacts += static_cast<double>(r.pair_contacts + r.wall_contacts);
        st.side_side += r.side_side_pairs;
        st.max_overlap = std::max(st.max_overlap, r.max_overlap);
    };
    TimeSeriesRecorder recorder(sample_every, o.bulk_margin, st.series, csv, pdf, bulk_pdf, profiles);
    auto time_series = [&](const gouge::CellSample& c, const auto& sc) { recorder(st.step, c, sc); };
    auto snapshots = [&](const gouge::CellSample& c, const auto& sc) {
        if (vtk && st.step % o.vtk_every == 0)
            vtk->write(c.time, sc.system(), sc.stepper().pair_contacts(), sc.stepper().wall_contacts(), dt);
    };
    auto progress = [&](const gouge::CellSample& c, const auto&) {
        if (c.strain < st.next_report) return;
        st.next_report += s.strain / 50.0;
        if (o.quiet) return;
        const auto& r = c.report;
        const gouge::CellMeasures m = gouge::measure(cell);
        const double el = std::chrono::duration<double>(clock::now() - t_shear).count();
        const double rate = (st.step - step_at_start) / std::max(el, 1e-9);
        const double eta = rate > 0 ? (total_steps - st.step) / rate : 0.0;
        fmt::print("  strain {:5.3f}  q/p {:6.3f}  nu {:.4f}  z {:.2f}  iter {:4d}  err {:.1e}  contacts {:5d}"
                   "  {:5.0f} steps/s  ETA {}\n",
                   c.strain, m.inv.q_over_p, m.solid_fraction, m.z.z, r.solve.iterations, r.natural_map_error,
                   r.pair_contacts + r.wall_contacts, rate, duration(std::max(0.0, eta)));
        std::fflush(stdout);
    };
    auto fc2d_export = [&](const gouge::CellSample&, const auto& sc) {
        if constexpr (Law::dofs == 2) {
            if (std::find(o.fc2d_at.begin(), o.fc2d_at.end(), st.step) == o.fc2d_at.end()) return;
            const auto file = dir / fmt::format("fc2d_step_{:06d}.dat", st.step);
            gouge::write_fc2d(gouge::fc2d_problem_of(sc.stepper().pair_contacts(),
                                                     std::span<const gouge::BodyMotion>(sc.system().motion)),
                              file);
            if (!o.quiet) fmt::print("  wrote {}\n", file.string());
        }
    };
    auto checkpoints = [&](const gouge::CellSample&, const auto&) {
        if (o.checkpoint_every > 0 && st.step % o.checkpoint_every == 0) write_checkpoint();
        if (o.stop_after_steps > 0 && st.step >= o.stop_after_steps) stop_requested = true;  // a simulated interruption
    };
    try {
        cell.shear_to(s.strain, [] { return !stop_requested; }, solver_statistics, time_series, snapshots, progress,
                      fc2d_export, gouge::RunGuard(o.guard, st.step), checkpoints);
        if (stop_requested) {
            status = "interrupted";
            message = "stopped by a signal";
            write_checkpoint();
        }
    } catch (const gouge::Error& e) {
        status = "failed";
        message = e.what();
    }
    csv.flush();
    RunRecord record{o, st, pdf, bulk_pdf, profiles, vtk, status, message,
                     st.wall_seconds + std::chrono::duration<double>(clock::now() - t_start).count(), sample_every};
    const nlohmann::json j = summary_json(record, cell);
    gouge::write_file_atomically(dir / "summary.json", j.dump(2) + "\n");
    write_tables(dir, record, cell, st.step > step_at_start);
    print_summary(j, dir, record, cell);
    const long step = st.step;
    if (status == "failed") {
        fmt::print(stderr, "gouge-shear: error: {} (results up to step {} are in {})\n", message, step, dir.string());
        return 3;
    }
    if (status == "interrupted") {
        fmt::print(stderr, "gouge-shear: interrupted at step {}; partial results and checkpoint.bin are in {} "
                   "(the same command with --resume continues)\n", step, dir.string());
        return 130;
    }
    return 0;
}

template <int... N>
int run_polygon(const Options& o, std::integer_sequence<int, N...>) {
    int rc = 2;
    ((o.sides == N ? (rc = run<gouge::RegularPolygon<N>>(o, gouge::Coulomb(o.mu_s)), true) : false) || ...);
    return rc;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    CLI::App app("Simple shear of polydisperse disks or polygons by contact dynamics (Moreau-Jean, NLGS). "
                 "Lengths in nominal diameters d, stresses in sigma_n units, density 1.",
                 "gouge-shear");
    gouge_cli::configure(app);
    declare_options(app, o);
    if (const auto status = gouge_cli::parse(app, argc, argv)) return *status;
    try {
        finish_options(app, o);
    } catch (const std::runtime_error& e) {  // gouge_cli::UsageError and gouge::Error: bad input
        fmt::print(stderr, "gouge-shear: error: {}\n", e.what());
        return 2;
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    try {
        if (o.shape == "polygon") return run_polygon(o, std::integer_sequence<int, POLYGON_SIDES>{});
        if (o.mu_r > 0.0) return run<gouge::Disk>(o, gouge::RollingFriction(o.mu_s, o.mu_r));
        return run<gouge::Disk>(o, gouge::Coulomb(o.mu_s));
    } catch (const std::exception& e) {
        fmt::print(stderr, "gouge-shear: error: {}\n", e.what());
        return 3;
    }
}
