// Micro-benchmarks of the parts of a step, and of a step against N, on Google
// Benchmark (filters, repetitions, aggregates, JSON/CSV out):
//
//   narrow/PAIR              collide() per shape pair (disk, 3-, 4-, 6-, 8-gon, walls): s_per_pair
//   broad/disk/N             CellGrid build + pair enumeration: s_per_particle
//   local/LAW                the exact local solve per law: s_per_solve
//   sweep/CELL/HOW           one NLGS sweep over a sheared cell's contacts: s_per_contact
//                            (HOW: contact-order, or strips/threads:T)
//   step/disk-tiled/N/threads:T  one full step (the stages' fractions, iterations,
//                            heap bytes per particle: system and stepper at their capacities)
//
// The packings: a 1000-disk shear cell is compacted and sheared a little
// (untimed, made once, only for the benchmarks that a filter keeps); for
// N = k·1000 it is tiled k times along the periodic x axis, so that every N
// has the same local structure (height, contacts per particle, iterations
// needed): the step's growth with N is then the cost per contact (caches,
// memory), not the NLGS's slower convergence in taller cells.
//
// Usage: gouge-bench-micro [--commit C] [--machine M] [--max-particles N] [Google Benchmark flags]
//   e.g. --benchmark_filter=narrow --benchmark_repetitions=5 --benchmark_out=micro.json --benchmark_out_format=json
// The commit and the machine go into the output's context.
#include <malloc.h>

#include <benchmark/benchmark.h>

#include <charconv>
#include <cstring>
#include <random>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "common/cli.hpp"
#include "gouge/gouge.hpp"

namespace {

using DiskCell = gouge::ShearCell<gouge::Disk, gouge::Coulomb>;
using RollingCell = gouge::ShearCell<gouge::Disk, gouge::RollingFriction>;

/// Heap bytes in use (glibc's mallinfo2: small blocks plus mmapped ones): the
/// difference over a scope is what its live objects hold, capacity slack included.
double heap_bytes_in_use() {
    const struct mallinfo2 m = mallinfo2();
    return static_cast<double>(m.uordblks + m.hblkhd);
}

/// Seconds per item, from `items` per iteration.
benchmark::Counter per_item(double items) {
    return benchmark::Counter(items, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

/// A compacted 1000-disk cell sheared to strain 0.02 (the base of every packing here).
template <class Law>
gouge::ShearCell<gouge::Disk, Law> sheared_cell(Law law, bool lees_edwards = false) {
    gouge::ShearCellSettings s;
    s.particles = 1000;
    s.lees_edwards = lees_edwards;
    s.compaction_tolerance = 1e-3;
    s.compaction_max_steps = 4000;
    gouge::ShearCell<gouge::Disk, Law> cell(s, law);
    cell.compact();
    cell.start_shear();
    while (cell.strain() < 0.02) cell.step();
    return cell;
}
const DiskCell& disk_cell() {
    static const DiskCell cell = sheared_cell(gouge::Coulomb(0.4));
    return cell;
}
const RollingCell& rolling_cell() {
    static const RollingCell cell = sheared_cell(gouge::RollingFriction(0.4, 0.1));
    return cell;
}

const RollingCell& rolling_lees_edwards_cell() {
    static const RollingCell cell = sheared_cell(gouge::RollingFriction(0.4, 0.1), true);
    return cell;
}

/// The system of `sys` repeated k times along x (walls widened, loads and masses scaled by k).
template <class S>
gouge::System<S> tiled(const gouge::System<S>& sys, int k) {
    gouge::System<S> out;
    out.box = sys.box;
    out.box.width = sys.box.width * k;
    out.gravity = sys.gravity;
    const std::size_t n = sys.particle_count();
    for (int c = 0; c < k; ++c)
        for (std::size_t i = 0; i < n; ++i) {
            out.shape.push_back(sys.shape[i]);
            gouge::Pose p = sys.pose[i];
            p.x.x() = sys.box.wrap(p.x.x()) + c * sys.box.width;
            out.pose.push_back(p);
            out.mass.push_back(sys.mass[i]);
            out.motion.push_back(sys.motion[i]);
        }
    for (std::size_t w = 0; w < sys.wall.size(); ++w) {
        out.wall.push_back(sys.wall[w]);
        out.wall_load.push_back(sys.wall_load[w] * k);
        gouge::BodyMotion m = sys.motion[sys.wall_body(w)];
        m.inv_mass_y /= k;
        out.motion.push_back(m);
    }
    return out;
}

void broad_phase(benchmark::State& state, int k) {
    const auto sys = tiled(disk_cell().system(), k);
    std::vector<gouge::Vec2> x;
    std::vector<double> r;
    for (std::size_t i = 0; i < sys.particle_count(); ++i) {
        x.push_back(sys.pose[i].x);
        r.push_back(sys.shape[i].radius);
    }
    gouge::CellGrid grid;
    std::size_t pairs = 0;
    for (auto _ : state) {
        grid.build(x, r, sys.box, 0.01);
        pairs = 0;
        grid.for_each_pair([&](std::uint32_t, std::uint32_t, const gouge::Vec2&) { ++pairs; });
        benchmark::DoNotOptimize(pairs);
    }
    const double n = static_cast<double>(sys.particle_count());
    state.counters["s_per_particle"] = per_item(n);
    state.counters["candidate_pairs_per_particle"] = static_cast<double>(pairs) / n;
}

/// collide() over random near-touching pairs of shape A against shape B.
template <class A, class B>
void narrow_pair(benchmark::State& state, A a, B b) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi), gap(-0.05, 0.05);
    std::vector<std::pair<gouge::Pose, gouge::Pose>> poses;
    const double reach = a.bounding_radius() + b.bounding_radius();
    for (int k = 0; k < 4096; ++k) {
        const double phi = angle(rng);
        // centres at a distance between the inscribed and circumscribed contact distances
        const double d = reach * (0.9 + 0.1 * std::uniform_real_distribution<double>(0, 1)(rng)) + gap(rng);
        poses.push_back(
            {gouge::Pose{{0.0, 0.0}, angle(rng)}, gouge::Pose{{d * std::cos(phi), d * std::sin(phi)}, angle(rng)}});
    }
    std::size_t points = 0;
    for (auto _ : state)
        for (const auto& [pa, pb] : poses) {
            gouge::ContactManifold m;
            collide(a, pa, b, pb, 0.01, m);
            points += static_cast<std::size_t>(m.count);
        }
    if (points == 0) state.SkipWithError("no contact point: the poses miss");
    state.counters["s_per_pair"] = per_item(static_cast<double>(poses.size()));
}

template <class A>
void narrow_wall(benchmark::State& state, A a) {
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi), gap(-0.02, 0.02);
    std::vector<gouge::Pose> poses;
    for (int k = 0; k < 4096; ++k)
        poses.push_back(gouge::Pose{{0.0, a.bounding_radius() * 0.95 + gap(rng)}, angle(rng)});
    const gouge::HorizontalWall w{0.0, 1.0, 0.0};
    std::size_t points = 0;
    for (auto _ : state)
        for (const auto& p : poses) {
            gouge::ContactManifold m;
            collide(a, p, w, 0.01, m);
            points += static_cast<std::size_t>(m.count);
        }
    if (points == 0) state.SkipWithError("no contact point: the poses miss");
    state.counters["s_per_pair"] = per_item(static_cast<double>(poses.size()));
}

/// The exact local solve over the local problems of a sheared cell's contacts at their converged state.
template <class Law, class Group>
void local_solves(benchmark::State& state, const Group& g, const std::vector<gouge::BodyMotion>& motion) {
    std::vector<std::pair<gouge::LocalProblem<Law::dofs>, typename Law::Parameters>> problems;
    for (const auto& r : g.rows) problems.emplace_back(gouge::detail::local_problem(r, motion[r.i], motion[r.j]), r.law);
    double sink = 0.0;
    for (auto _ : state) {
        for (const auto& [p, k] : problems) sink += Law::solve(p, k)[0];
        benchmark::DoNotOptimize(sink);
    }
    if (!std::isfinite(sink)) state.SkipWithError("a non-finite impulse");
    state.counters["s_per_solve"] = per_item(static_cast<double>(problems.size()));
}

/// Times 100 NLGS sweeps from a cell's state over its pairs and walls (and a
/// Lees–Edwards cell's rows across its sliding boundary, `images`): in contact
/// order (threads 0), or on the strips of the cell's schedule with T threads.
template <class Cell, class P, class W, class... Images>
void time_sweeps(benchmark::State& state, const Cell& cell, int threads, P& pairs, W& walls, Images... images) {
    const auto& sys = cell.system();
    const double contacts = static_cast<double>(pairs.size() + walls.size() + (images.size() + ... + std::size_t{0}));
    gouge::NlgsSettings ns;
    ns.tolerance = 1e-300;  // never converges: every call makes exactly max_iterations sweeps
    ns.max_iterations = 100;
    auto m = sys.motion;
    if (threads == 0) {
        for (auto _ : state) (void)gouge::nlgs(std::span<gouge::BodyMotion>(m), ns, pairs, walls, images...);
    } else {
        const int strips = gouge::strip_count(sys.box.width, cell.settings().d_max + cell.settings().alert);
        const auto sched = gouge::strip_schedule(strips, std::span<const gouge::Pose>(sys.pose),
                                                 std::span<const gouge::BodyMotion>(sys.motion), sys.box, pairs, walls);
        if (!sched.usable()) {
            state.SkipWithError("the cell is too narrow for the strips");
            return;
        }
        for (auto _ : state)
            (void)gouge::strip_nlgs(sched, threads, std::span<gouge::BodyMotion>(m), ns, images..., pairs, walls);
    }
    state.counters["s_per_contact"] = per_item(contacts * ns.max_iterations);
}

/// One NLGS sweep per contact of a wall cell.
template <class Cell>
void sweeps(benchmark::State& state, const Cell& (*cell_of)(), int threads) {
    const Cell& cell = cell_of();
    auto pairs = cell.stepper().pair_contacts();
    auto walls = cell.stepper().wall_contacts();
    time_sweeps(state, cell, threads, pairs, walls);
}

/// One NLGS sweep per contact of a Lees–Edwards cell, its rows across the
/// sliding boundary included.
void lees_edwards_sweeps(benchmark::State& state, int threads) {
    const RollingCell& cell = rolling_lees_edwards_cell();
    const auto& all = cell.stepper().pair_contacts();  // the images appended last
    auto across = cell.stepper().image_contacts();
    gouge::ContactGroup<gouge::RollingFriction> inside, walls;
    inside.rows.assign(all.rows.begin(), all.rows.end() - static_cast<std::ptrdiff_t>(across.size()));
    time_sweeps(state, cell, threads, inside, walls,
                gouge::ImageContacts<gouge::RollingFriction>{across, cell.system().lees_edwards->body});
}

/// A full step of k tiled cells, with memory per particle.
void step_of_tiled_cell(benchmark::State& state, int k, int threads) {
    const DiskCell& base = disk_cell();
    const std::size_t n = static_cast<std::size_t>(k) * base.system().particle_count();
    const double before = heap_bytes_in_use();
    auto sys = tiled(base.system(), k);
    auto settings = base.stepper().settings();
    settings.threads = threads;
    settings.compute_error = false;
    gouge::MoreauJean<gouge::Disk, gouge::Coulomb, gouge::RoughWall> stepper(gouge::Coulomb(0.4), gouge::RoughWall{},
                                                                             settings);
    for (int w = 0; w < 3; ++w) (void)stepper.step(sys);  // warm start established
    gouge::StageSeconds stages;
    double iterations = 0.0, contacts = 0.0;
    for (auto _ : state) {
        const auto r = stepper.step(sys);
        stages += r.seconds;
        iterations += r.solve.iterations;
        contacts += static_cast<double>(r.pair_contacts + r.wall_contacts);
    }
    const double steps = static_cast<double>(state.iterations());
    const double total = stages.total();
    state.counters["iterations_per_step"] = iterations / steps;
    state.counters["contacts_per_particle"] = contacts / steps / static_cast<double>(n);
    state.counters["detect_fraction"] = (stages.detect + stages.rows) / total;
    state.counters["solve_fraction"] = stages.solve / total;
    state.counters["heap_bytes_per_particle"] = (heap_bytes_in_use() - before) / static_cast<double>(n);
}

void register_all(long max_particles) {
    using benchmark::RegisterBenchmark;
    RegisterBenchmark("narrow/disk-disk", narrow_pair<gouge::Disk, gouge::Disk>, gouge::Disk{0.5}, gouge::Disk{0.4});
    RegisterBenchmark("narrow/3gon-3gon", narrow_pair<gouge::RegularPolygon<3>, gouge::RegularPolygon<3>>,
                      gouge::RegularPolygon<3>{0.5}, gouge::RegularPolygon<3>{0.4});
    RegisterBenchmark("narrow/4gon-4gon", narrow_pair<gouge::RegularPolygon<4>, gouge::RegularPolygon<4>>,
                      gouge::RegularPolygon<4>{0.5}, gouge::RegularPolygon<4>{0.4});
    RegisterBenchmark("narrow/6gon-6gon", narrow_pair<gouge::RegularPolygon<6>, gouge::RegularPolygon<6>>,
                      gouge::RegularPolygon<6>{0.5}, gouge::RegularPolygon<6>{0.4});
    RegisterBenchmark("narrow/8gon-8gon", narrow_pair<gouge::RegularPolygon<8>, gouge::RegularPolygon<8>>,
                      gouge::RegularPolygon<8>{0.5}, gouge::RegularPolygon<8>{0.4});
    RegisterBenchmark("narrow/disk-wall", narrow_wall<gouge::Disk>, gouge::Disk{0.5});
    RegisterBenchmark("narrow/8gon-wall", narrow_wall<gouge::RegularPolygon<8>>, gouge::RegularPolygon<8>{0.5});
    RegisterBenchmark("local/coulomb", [](benchmark::State& s) {
        local_solves<gouge::Coulomb>(s, disk_cell().stepper().pair_contacts(), disk_cell().system().motion);
    });
    RegisterBenchmark("local/rolling-friction", [](benchmark::State& s) {
        local_solves<gouge::RollingFriction>(s, rolling_cell().stepper().pair_contacts(),
                                             rolling_cell().system().motion);
    });
    RegisterBenchmark("local/rough-wall", [](benchmark::State& s) {
        local_solves<gouge::RoughWall>(s, disk_cell().stepper().wall_contacts(), disk_cell().system().motion);
    });
    for (int threads : {0, 1, 2}) {  // 0: in contact order; T: on the strips with T threads
        const std::string how = threads == 0 ? std::string("contact-order") : fmt::format("strips/threads:{}", threads);
        RegisterBenchmark(fmt::format("sweep/disk-coulomb/{}", how).c_str(), sweeps<DiskCell>, &disk_cell, threads)
            ->UseRealTime();
        RegisterBenchmark(fmt::format("sweep/disk-rolling/{}", how).c_str(), sweeps<RollingCell>, &rolling_cell,
                          threads)
            ->UseRealTime();
        RegisterBenchmark(fmt::format("sweep/disk-rolling-lees-edwards/{}", how).c_str(), lees_edwards_sweeps, threads)
            ->UseRealTime();
    }
    for (int k : {1, 3, 10, 30, 100}) {
        if (1000L * k > max_particles) break;
        RegisterBenchmark(fmt::format("broad/disk/{}", 1000 * k).c_str(), broad_phase, k);
        for (int threads : {1, 2})
            RegisterBenchmark(fmt::format("step/disk-tiled/{}/threads:{}", 1000 * k, threads).c_str(),
                              step_of_tiled_cell, k, threads)
                ->UseRealTime()
                ->Unit(benchmark::kMillisecond);
    }
}

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);  // takes the --benchmark_* flags out of argv
    std::string commit = "unknown", machine = "unknown";
    long max_particles = 100000;
    CLI::App app("Micro-benchmarks of the parts of a step (Google Benchmark; its --benchmark_* flags also apply).",
                 "gouge-bench-micro");
    gouge_cli::configure(app, false);
    app.add_option("--commit", commit, "commit measured (in the output's context)");
    app.add_option("--machine", machine, "machine measured on (in the output's context)");
    gouge_cli::number(app, "max-particles", max_particles, "largest tiled cell of the step benchmarks", 1000, 100000);
    if (const auto status = gouge_cli::parse(app, argc, argv)) return *status;
    benchmark::AddCustomContext("commit", commit);
    benchmark::AddCustomContext("machine", machine);
    register_all(max_particles);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
}
