// Shear-cell step benchmark: a compacted disk packing is sheared to a strain
// of --warmup-strain, then --steps steps are timed. One contact update = one
// local solve with its velocity exchange. Prints one CSV row per case, with the
// settings in force that change the trajectory (the swept alert, the
// redetections, the test per contact: the shape's default unless given).
// Usage: gouge-bench-shear-step [--particles N] [--mu-r X] [--shape disk|polygon --sides 3|4|6|8] [--steps K]
//        [--lees-edwards] [--threads T] [--overlap-per-step E]
//        [--warmup-strain G] [--commit C] [--machine M] [--header]
#include <chrono>
#include <iostream>
#include <optional>

#include <fmt/format.h>

#include "bench_cli.hpp"
#include "gouge/gouge.hpp"

namespace {

int compaction_steps = 20000;  // cap on the (untimed) preparation
int threads = 1;               // NLGS threads of the timed steps
bool lees_edwards = false;     // the wall-free Lees-Edwards cell instead of the walls
bool conjugate_gradient = false;  // NNCG-accelerated NLGS in the timed steps (the warm-up without)
std::optional<double> overlap_per_step;  // the test per contact's epsilon; unset: the shape's default

template <class S, class Law>
void run(const std::string& shape, std::size_t n, double mu_r, Law law, int steps, double warmup,
         const std::string& commit, const std::string& machine) {
    gouge::ShearCellSettings s;
    s.particles = n;
    s.compaction_max_steps = compaction_steps;
    s.threads = threads;
    s.lees_edwards = lees_edwards;
    s.compaction_tolerance = 1e-3;  // the preparation is not timed: a looser solve is enough
    s.overlap_per_step = overlap_per_step;
    gouge::ShearCell<S, Law> cell(s, law);
    cell.compact();
    cell.start_shear();
    while (cell.strain() < warmup) cell.step();
    if (conjugate_gradient) cell.set_conjugate_gradient(true);  // the same state as without it
    gouge::StageSeconds stages;
    double iters = 0, contacts = 0, side_side = 0;
    std::size_t updates = 0, converged = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) {
        const auto c = cell.step();
        const auto& r = c.report;
        stages += r.seconds;
        iters += r.solve.iterations;
        contacts += static_cast<double>(r.pair_contacts + r.wall_contacts);
        side_side += static_cast<double>(r.side_side_pairs);
        updates += r.solve.updates;
        converged += r.solve.converged;
    }
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double step_time = stages.total();
    fmt::print("{},{},{},{},{},{},{:.4f},{:.3f},{:.1f},{:.1f},{:.1f},{:.4g},{:.4f},{:.4f},{:.4f},{:.4f},{:.3f},{},{},{},{},{}\n", commit, machine,
               shape, n, mu_r, steps, total, steps / total, contacts / steps, side_side / steps, iters / steps,
               double(updates) / step_time, stages.detect / step_time, stages.rows / step_time,
               stages.warm_start / step_time, stages.solve / step_time,
               double(converged) / steps, threads, lees_edwards ? "lees-edwards" : "walls",
               cell.settings().alert_sweep, cell.settings().redetect, cell.overlap_per_step());
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    long long n = 1000, steps = 100;
    double mu_r = 0.0, warmup = 0.05;
    std::string shape = "disk";
    int sides = 8;
    gouge::bench::Provenance where;
    CLI::App app("Times shear-cell steps of a disk packing.", "gouge-bench-shear-step");
    gouge_cli::configure(app, false);
    using gouge_cli::number;
    number(app, "particles", n, "number of disks", 2, 100000000);
    number(app, "mu-r", mu_r, "rolling friction (0: Coulomb law)", 0.0, 10.0);
    app.add_option("--shape", shape, "particle shape")->check(CLI::IsMember({"disk", "polygon"}));
    number(app, "sides", sides, "polygon sides (3, 4, 6 or 8)", 3, 8);
    number(app, "steps", steps, "timed steps", 1, 100000000);
    number(app, "warmup-strain", warmup, "strain sheared before timing", 0.0, 10.0);
    number(app, "threads", threads, "NLGS threads", 1, 256);
    app.add_flag("--lees-edwards", lees_edwards, "the wall-free Lees-Edwards cell (default: the walls)");
    app.add_flag("--conjugate-gradient", conjugate_gradient,
                 "NNCG-accelerated NLGS in the timed steps (serial, contact order; the warm-up without it)");
    number(app, "overlap-per-step", overlap_per_step,
           fmt::format("the test per contact's epsilon (0: off; default: the shape's, {} for polygons, 0 for disks)",
                       gouge::polygon_overlap_per_step), 0.0, 1.0);
    number(app, "compaction-steps", compaction_steps, "cap on the compaction steps of the preparation", 1, 1000000);
    gouge::bench::add_provenance(app, where);
    if (const auto status = gouge_cli::parse(app, argc, argv)) return *status;
    const std::string& commit = where.commit;
    const std::string& machine = where.machine;
    if (where.header)
        fmt::print("commit,machine,shape,particles,mu_r,steps,seconds,steps_per_second,contacts,side_side_pairs,"
                   "iterations_per_step,contact_updates_per_second,detect_fraction,rows_fraction,warm_start_fraction,solve_fraction,"
                   "converged_fraction,threads,cell,alert_sweep,redetect,overlap_per_step\n");
    const auto N = static_cast<std::size_t>(n);
    const gouge::Coulomb coulomb(0.4);
    if (shape == "polygon") {
        const std::string name = fmt::format("polygon{}", sides);
        switch (sides) {
            case 3: run<gouge::RegularPolygon<3>>(name, N, 0.0, coulomb, int(steps), warmup, commit, machine); break;
            case 4: run<gouge::RegularPolygon<4>>(name, N, 0.0, coulomb, int(steps), warmup, commit, machine); break;
            case 6: run<gouge::RegularPolygon<6>>(name, N, 0.0, coulomb, int(steps), warmup, commit, machine); break;
            case 8: run<gouge::RegularPolygon<8>>(name, N, 0.0, coulomb, int(steps), warmup, commit, machine); break;
            default: fmt::print(stderr, "gouge-bench-shear-step: error: --sides must be 3, 4, 6 or 8\n"); return 2;
        }
    } else if (mu_r > 0.0) {
        run<gouge::Disk>("disk", N, mu_r, gouge::RollingFriction(0.4, mu_r), int(steps), warmup, commit, machine);
    } else {
        run<gouge::Disk>("disk", N, 0.0, coulomb, int(steps), warmup, commit, machine);
    }
}
