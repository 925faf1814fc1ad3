// Micro-benchmarks of the parts of a step, and of a step against N.
//
//   broad    CellGrid build + pair enumeration, ns per particle
//   narrow   collide() per shape pair (disk, 3-, 4-, 6-, 8-gon, and walls), ns per pair
//   local    the exact local solve per law (Coulomb, rolling friction, rough wall), ns per solve
//   sweep    one NLGS sweep over a sheared cell's contacts, ns per contact (1 and 2 threads)
//   step     one full step against N = 1e3 ... 1e5 particles, with the heap bytes per particle
//            (system and stepper, all their arrays at their capacities)
//
// The packings: a 1000-disk shear cell is compacted and sheared a little
// (untimed); for N = k·1000 it is tiled k times along the periodic x axis, so
// that every N has the same local structure (height, contacts per particle,
// iterations needed): the step's growth with N is then the cost per contact
// (caches, memory), not the NLGS's slower convergence in taller cells
// (docs/performance.md gives both).
//
// Prints CSV rows: commit,machine,benchmark,case,particles,threads,metric,value
// Usage: gouge-bench-micro [--only NAME] [--max-particles N] [--commit C] [--machine M] [--header]
#include <chrono>
#include <malloc.h>
#include <iostream>
#include <random>
#include <string>

#include <fmt/format.h>

#include "bench_cli.hpp"
#include "gouge/gouge.hpp"

namespace {

using clock_type = std::chrono::steady_clock;
gouge::bench::Provenance where;

void row(const std::string& bench, const std::string& which, std::size_t n, int threads, const std::string& metric,
         double value) {
    fmt::print("{},{},{},{},{},{},{},{:.6g}\n", where.commit, where.machine, bench, which, n, threads, metric, value);
    std::fflush(stdout);
}

double seconds_since(clock_type::time_point t0) {
    return std::chrono::duration<double>(clock_type::now() - t0).count();
}

/// Heap bytes in use (glibc's mallinfo2: small blocks plus mmapped ones): the
/// difference over a scope is what its live objects hold, capacity slack included.
double heap_bytes_in_use() {
    const struct mallinfo2 m = mallinfo2();
    return static_cast<double>(m.uordblks + m.hblkhd);
}

/// Runs f repeatedly for at least `budget` seconds; returns seconds per call.
template <class F>
double time_per_call(F&& f, double budget = 0.3) {
    std::size_t calls = 0;
    const auto t0 = clock_type::now();
    double t = 0.0;
    do {
        f();
        ++calls;
        t = seconds_since(t0);
    } while (t < budget);
    return t / static_cast<double>(calls);
}

using DiskCell = gouge::ShearCell<gouge::Disk, gouge::Coulomb>;

/// A compacted 1000-disk cell sheared to strain 0.02 (the base of every packing here).
template <class Law = gouge::Coulomb>
gouge::ShearCell<gouge::Disk, Law> base_cell(Law law = Law(0.4), std::size_t particles = 1000) {
    gouge::ShearCellSettings s;
    s.particles = particles;
    s.compaction_tolerance = 1e-3;
    s.compaction_max_steps = 4000;
    gouge::ShearCell<gouge::Disk, Law> cell(s, law);
    cell.compact();
    cell.start_shear();
    while (cell.strain() < 0.02) cell.step();
    return cell;
}

/// The system of `cell` repeated k times along x (walls widened, loads and masses scaled by k).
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

void broad_phase(const gouge::System<gouge::Disk>& base, std::size_t max_n) {
    for (int k : {1, 3, 10, 30, 100}) {
        if (static_cast<std::size_t>(k) * base.particle_count() > max_n) break;
        const auto sys = tiled(base, k);
        std::vector<gouge::Vec2> x;
        std::vector<double> r;
        for (std::size_t i = 0; i < sys.particle_count(); ++i) {
            x.push_back(sys.pose[i].x);
            r.push_back(sys.shape[i].radius);
        }
        gouge::CellGrid grid;
        std::size_t pairs = 0;
        const double t = time_per_call([&] {
            grid.build(x, r, sys.box, 0.01);
            pairs = 0;
            grid.for_each_pair([&](std::uint32_t, std::uint32_t, const gouge::Vec2&) { ++pairs; });
        });
        const double n = static_cast<double>(sys.particle_count());
        row("broad", "disk", sys.particle_count(), 1, "ns_per_particle", t / n * 1e9);
        row("broad", "disk", sys.particle_count(), 1, "candidate_pairs_per_particle", pairs / n);
    }
}

/// ns per collide() call over random near-touching pairs of shape A against shape B.
template <class A, class B>
void narrow_pair(const std::string& name, const A& a, const B& b) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi), gap(-0.05, 0.05);
    std::vector<std::pair<gouge::Pose, gouge::Pose>> poses;
    const double reach = a.bounding_radius() + b.bounding_radius();
    for (int k = 0; k < 4096; ++k) {
        const double phi = angle(rng);
        // centres at a distance between the inscribed and circumscribed contact distances
        const double d = reach * (0.9 + 0.1 * std::uniform_real_distribution<double>(0, 1)(rng)) + gap(rng);
        poses.push_back({gouge::Pose{{0.0, 0.0}, angle(rng)}, gouge::Pose{{d * std::cos(phi), d * std::sin(phi)}, angle(rng)}});
    }
    std::size_t frames = 0;
    const double t = time_per_call([&] {
        for (const auto& [pa, pb] : poses) {
            gouge::ContactManifold fp;
            collide(a, pa, b, pb, 0.01, fp);
            frames += static_cast<std::size_t>(fp.count);
        }
    });
    row("narrow", name, 0, 1, "ns_per_pair", t / static_cast<double>(poses.size()) * 1e9);
    if (frames == 0) fmt::print(stderr, "gouge-bench-micro: no frame for {}\n", name);
}

template <class A>
void narrow_wall(const std::string& name, const A& a) {
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi), gap(-0.02, 0.02);
    std::vector<gouge::Pose> poses;
    for (int k = 0; k < 4096; ++k) poses.push_back(gouge::Pose{{0.0, a.bounding_radius() * 0.95 + gap(rng)}, angle(rng)});
    const gouge::HorizontalWall w{0.0, 1.0, 0.0};
    std::size_t frames = 0;
    const double t = time_per_call([&] {
        for (const auto& p : poses) {
            gouge::ContactManifold fp;
            collide(a, p, w, 0.01, fp);
            frames += static_cast<std::size_t>(fp.count);
        }
    });
    row("narrow", name, 0, 1, "ns_per_pair", t / static_cast<double>(poses.size()) * 1e9);
    if (frames == 0) fmt::print(stderr, "gouge-bench-micro: no frame for {}\n", name);
}

void narrow_phase() {
    narrow_pair("disk-disk", gouge::Disk{0.5}, gouge::Disk{0.4});
    narrow_pair("3gon-3gon", gouge::RegularPolygon<3>{0.5}, gouge::RegularPolygon<3>{0.4});
    narrow_pair("4gon-4gon", gouge::RegularPolygon<4>{0.5}, gouge::RegularPolygon<4>{0.4});
    narrow_pair("6gon-6gon", gouge::RegularPolygon<6>{0.5}, gouge::RegularPolygon<6>{0.4});
    narrow_pair("8gon-8gon", gouge::RegularPolygon<8>{0.5}, gouge::RegularPolygon<8>{0.4});
    narrow_wall("disk-wall", gouge::Disk{0.5});
    narrow_wall("8gon-wall", gouge::RegularPolygon<8>{0.5});
}

/// ns per exact local solve over the local problems of a sheared cell's contacts at their converged state.
template <class Law, class Group>
void local_solves(const std::string& name, const Group& g, const std::vector<gouge::BodyMotion>& motion) {
    std::vector<gouge::LocalProblem<Law::dofs>> problems;
    for (const auto& r : g.rows) problems.push_back(gouge::detail::local_problem(r, motion[r.i], motion[r.j]));
    double sink = 0.0;
    const double t = time_per_call([&] {
        for (const auto& p : problems) sink += Law::solve(p)[0];
    });
    row("local", name, problems.size(), 1, "ns_per_solve", t / static_cast<double>(problems.size()) * 1e9);
    if (!std::isfinite(sink)) fmt::print(stderr, "gouge-bench-micro: non-finite impulse in {}\n", name);
}

/// ns per contact of one NLGS sweep (serial) and of one parallel iteration on 2 threads.
template <class Cell>
void sweeps(const std::string& name, const Cell& cell) {
    const auto& sys = cell.system();
    auto pairs = cell.stepper().pair_contacts();
    auto walls = cell.stepper().wall_contacts();
    const double contacts = static_cast<double>(pairs.size() + walls.size());
    gouge::NlgsSettings ns;
    ns.tolerance = 1e-300;  // never converges: every call makes exactly max_iterations sweeps
    ns.max_iterations = 100;
    {
        auto m = sys.motion;
        const double t = time_per_call([&] { (void)gouge::nlgs(std::span<gouge::BodyMotion>(m), ns, pairs, walls); });
        row("sweep", name, sys.particle_count(), 1, "ns_per_contact", t / ns.max_iterations / contacts * 1e9);
    }
    gouge::ThreadTeam team(2);
    const auto sched = gouge::strip_schedule(2, std::span<const gouge::Pose>(sys.pose),
                                             std::span<const gouge::BodyMotion>(sys.motion), sys.box,
                                             2.0 * 0.6 + 0.01, pairs, walls);
    if (!sched.usable) return;
    auto m = sys.motion;
    const double t = time_per_call(
        [&] { (void)gouge::parallel_nlgs(team, sched, std::span<gouge::BodyMotion>(m), ns, pairs, walls); });
    row("sweep", name, sys.particle_count(), 2, "ns_per_contact", t / ns.max_iterations / contacts * 1e9);
}

/// A full step against N (tiled cells), with memory per particle.
void steps_against_n(const DiskCell& base, std::size_t max_n) {
    const auto settings = base.stepper().settings();
    for (int k : {1, 3, 10, 30, 100}) {
        const std::size_t n = static_cast<std::size_t>(k) * base.system().particle_count();
        if (n > max_n) break;
        for (int threads : {1, 2}) {
            const double before = heap_bytes_in_use();
            auto sys = tiled(base.system(), k);
            auto st = settings;
            st.threads = threads;
            st.compute_error = false;
            gouge::MoreauJean<gouge::Disk, gouge::Coulomb, gouge::RoughWall> stepper(gouge::Coulomb(0.4), gouge::RoughWall{}, st);
            for (int w = 0; w < 3; ++w) (void)stepper.step(sys);  // warm start established
            const int steps = k >= 30 ? 5 : 20;
            double detect = 0.0, solve = 0.0, total = 0.0, iterations = 0.0, updates = 0.0, contacts = 0.0;
            for (int s = 0; s < steps; ++s) {
                const auto r = stepper.step(sys);
                detect += r.seconds.detect + r.seconds.rows;  // the detection and its rows, as before the stages
                solve += r.seconds.solve;
                total += r.seconds.total();
                iterations += r.solve.iterations;
                updates += static_cast<double>(r.solve.updates);
                contacts += static_cast<double>(r.pair_contacts + r.wall_contacts);
            }
            const double per_particle = (heap_bytes_in_use() - before) / static_cast<double>(n);
            row("step", "disk-tiled", n, threads, "seconds_per_step", total / steps);
            row("step", "disk-tiled", n, threads, "iterations_per_step", iterations / steps);
            row("step", "disk-tiled", n, threads, "contacts_per_particle", contacts / steps / static_cast<double>(n));
            row("step", "disk-tiled", n, threads, "ns_per_contact_update", total / updates * 1e9);
            row("step", "disk-tiled", n, threads, "detect_fraction", detect / total);
            row("step", "disk-tiled", n, threads, "solve_fraction", solve / total);
            row("step", "disk-tiled", n, threads, "heap_bytes_per_particle", per_particle);
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    std::string only = "all";
    long long max_n = 100000;
    gouge::CommandLine cli("gouge-bench-micro", "Micro-benchmarks of the parts of a step, and a step against N.");
    cli.option("only", only, "one benchmark", {"all", "broad", "narrow", "local", "sweep", "step"})
        .option("max-particles", max_n, "largest N of the broad-phase and step benchmarks", 1000, 100000);
    gouge::bench::add_provenance(cli, where);
    if (const auto status = gouge::bench::parse_or_exit(cli, argc, argv, "gouge-bench-micro")) return *status;
    if (where.header) fmt::print("commit,machine,benchmark,case,particles,threads,metric,value\n");
    const auto all = [&](const char* name) { return only == "all" || only == name; };
    const auto maxn = static_cast<std::size_t>(max_n);
    if (all("narrow")) narrow_phase();
    if (!(all("broad") || all("local") || all("sweep") || all("step"))) return 0;
    const DiskCell disks = base_cell();
    if (all("broad")) broad_phase(disks.system(), maxn);
    if (all("local") || all("sweep")) {
        const auto rolling = base_cell<gouge::RollingFriction>(gouge::RollingFriction(0.4, 0.1));
        if (all("local")) {
            local_solves<gouge::Coulomb>("coulomb", disks.stepper().pair_contacts(), disks.system().motion);
            local_solves<gouge::RollingFriction>("rolling-friction", rolling.stepper().pair_contacts(),
                                                 rolling.system().motion);
            local_solves<gouge::RoughWall>("rough-wall", disks.stepper().wall_contacts(), disks.system().motion);
        }
        if (all("sweep")) {
            sweeps("disk-coulomb", disks);
            sweeps("disk-rolling", rolling);
        }
    }
    if (all("step")) steps_against_n(disks, maxn);
}
