// The scenes that break contact solvers (issue 6): mass ratios up to 1e3, a
// tall stack of squares, nearly parallel sides, coincident centres, a jammed
// packing sheared fast. Each must give the right answer or fail loudly.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <numbers>

#include "gouge/collide/disk_disk.hpp"
#include "gouge/collide/polygon_polygon.hpp"
#include "gouge/law/coulomb.hpp"
#include "gouge/law/rough_wall.hpp"
#include "gouge/scene/run_guard.hpp"
#include "gouge/scene/shear_cell.hpp"
#include "gouge/scene/state_hash.hpp"
#include "gouge/solver/moreau_jean.hpp"
#include "gouge/solver/parallel_nlgs.hpp"

using namespace gouge;

namespace {
StepSettings tight(double dt, int cap = 200000) {
    StepSettings s;
    s.dt = dt;
    s.alert = 0.05;
    s.overlap_correction = 0.0;  // the cases below are for the gap term max(g, 0)/h
    s.nlgs.tolerance = 1e-12;
    s.nlgs.max_iterations = cap;
    return s;
}
}  // namespace

TEST_CASE("Mass ratios up to 1e3: a column of disks of alternating density carries the weight above", "[solver][stress]") {
    for (double ratio : {1.0, 1e2, 1e3}) {
        System<Disk> sys;
        const int n = 6;
        for (int k = 0; k < n; ++k) sys.add_particle(Disk{0.5}, Pose{{0.0, 0.5 + k}, 0.0}, k % 2 ? ratio : 1.0);
        sys.add_wall(HorizontalWall{0.0, 1.0, 0.0});
        sys.gravity = {0.0, -10.0};
        const double h = 1e-3;
        MoreauJean<Disk, Coulomb, Coulomb> stepper(Coulomb(0.4), Coulomb(0.4), tight(h));
        for (int s = 0; s < 5; ++s) REQUIRE(stepper.step(sys).solve.converged);
        INFO("mass ratio " << ratio);
        // contact k (between disks k-1 and k) carries the weight of disks k..n-1
        const auto& p = stepper.pair_contacts();
        REQUIRE(p.size() == n - 1);
        for (std::size_t c = 0; c < p.size(); ++c) {
            const auto& r = p.rows[c];
            const std::uint32_t upper = std::max(r.i, r.j);
            double above = 0.0;
            for (std::uint32_t k = upper; k < n; ++k) above += sys.mass[k] * 10.0;
            CHECK(r.R[0] / h == Approx(above).epsilon(1e-8));
        }
        for (int k = 0; k < n; ++k) CHECK(std::abs(sys.motion[k].vy) < 1e-10);
    }
}

TEST_CASE("A stack of 20 squares stands, each side-side pair carrying the weight above", "[solver][stress][polygon]") {
    const RegularPolygon<4> sq{std::sqrt(0.5)};
    System<RegularPolygon<4>> sys;
    const int n = 20;
    for (int k = 0; k < n; ++k) sys.add_particle(sq, Pose{{0.0, 0.5 + k}, std::numbers::pi / 4});
    sys.add_wall(HorizontalWall{0.0, 1.0, 0.0});
    sys.gravity = {0.0, -10.0};
    const double h = 1e-3;
    StepSettings st = tight(h);
    // NLGS carries the weight down one pair per sweep: from a cold start a 20-stack takes ~2000 sweeps for a quad
    // norm of 1e-6 and over 2e5 for 1e-9 (measured); the test asks for 1e-6 and forces to 1e-4
    st.nlgs.tolerance = 1e-6;
    MoreauJean<RegularPolygon<4>, Coulomb, Coulomb> stepper(Coulomb(0.4), Coulomb(0.4), st);
    int iterations = 0;
    for (int s = 0; s < 50; ++s) {
        const auto r = stepper.step(sys);
        REQUIRE(r.solve.converged);
        iterations = std::max(iterations, r.solve.iterations);
    }
    INFO("most iterations in a step: " << iterations);
    const auto& p = stepper.pair_contacts();
    REQUIRE(p.size() == 2 * (n - 1));  // two points per side-side pair
    for (std::size_t c = 0; c < p.size(); c += 2) {
        const std::uint32_t upper = std::max(p.rows[c].i, p.rows[c].j);
        CHECK((p.rows[c].R[0] + p.rows[c + 1].R[0]) / h == Approx(10.0 * (n - upper)).epsilon(1e-4));
    }
    for (int k = 0; k < n; ++k) {
        CHECK(std::abs(sys.pose[k].x.x()) < 1e-6);
        CHECK(std::abs(sys.pose[k].theta - std::numbers::pi / 4) < 1e-6);
    }
}

TEST_CASE("Nearly parallel sides: two points with finite frames for tilts down to 1e-12", "[geometry][stress][polygon]") {
    const RegularPolygon<4> sq{std::sqrt(0.5)};
    for (double tilt : {1e-3, 1e-6, 1e-9, 1e-12, 0.0}) {
        INFO("tilt " << tilt);
        ContactManifold fp;
        collide(sq, Pose{{0.0, 0.0}, std::numbers::pi / 4}, sq, Pose{{0.3, 1.0 - 1e-4}, std::numbers::pi / 4 + tilt},
                0.05, fp);
        REQUIRE(fp.count == 2);
        for (int k = 0; k < 2; ++k) {
            CHECK(std::isfinite(fp.point[k].gap));
            CHECK(fp.point[k].normal.norm() == Approx(1.0));
            CHECK(std::abs(fp.point[k].normal.y()) == Approx(1.0).margin(1e-3));
        }
    }
}

TEST_CASE("Coincident centres: finite unit normals, and a step that does not produce NaN", "[geometry][stress]") {
    ContactManifold fd;
    collide(Disk{0.5}, Pose{{1.0, 1.0}, 0.0}, Disk{0.3}, Pose{{1.0, 1.0}, 0.0}, 0.01, fd);
    REQUIRE(fd.count == 1);
    CHECK(fd.point[0].normal.norm() == Approx(1.0));
    CHECK(fd.point[0].gap == Approx(-0.8));
    ContactManifold fp;
    collide(RegularPolygon<6>{0.5}, Pose{{1.0, 1.0}, 0.2}, RegularPolygon<3>{0.4}, Pose{{1.0, 1.0}, 1.0}, 0.01, fp);
    REQUIRE(fp.count >= 1);
    for (int k = 0; k < fp.count; ++k) CHECK(fp.point[k].normal.norm() == Approx(1.0));
    // two coincident disks on a floor: pushed apart (g/h), everything stays finite
    System<Disk> sys;
    sys.add_particle(Disk{0.5}, Pose{{0.0, 0.5}, 0.0});
    sys.add_particle(Disk{0.5}, Pose{{0.0, 0.5}, 0.0});
    sys.add_wall(HorizontalWall{0.0, 1.0, 0.0});
    sys.gravity = {0.0, -10.0};
    StepSettings st = tight(1e-3, 10000);
    st.overlap_correction = 1.0;
    MoreauJean<Disk, Coulomb, Coulomb> stepper(Coulomb(0.4), Coulomb(0.4), st);
    for (int s = 0; s < 200; ++s) stepper.step(sys);
    for (std::size_t i = 0; i < 2; ++i) {
        CHECK(std::isfinite(sys.pose[i].x.x()));
        CHECK(std::isfinite(sys.pose[i].x.y()));
    }
    // g/h removes the whole overlap in one step: they separate (fast: a velocity of d/h)
    CHECK((sys.pose[0].x - sys.pose[1].x).norm() >= 1.0 - 1e-9);
}

TEST_CASE("A jammed packing sheared fast: the run either converges or the guard stops it by name", "[scene][stress]") {
    ShearCellSettings s;
    s.particles = 120;
    s.inertial_number = 0.5;  // five hundred times the study's rate
    s.strain = 0.2;
    s.strain_per_step = 5e-3;
    s.max_iterations = 50;
    s.overlap_correction = 0.0;
    ShearCell<Disk, Coulomb> cell(s, Coulomb(0.4));
    cell.compact();
    cell.start_shear();
    GuardSettings g;
    g.max_overlap = 0.02;
    g.max_unconverged_steps = 5;
    std::string what;
    double worst_overlap = 0.0;
    int streak = 0, worst_streak = 0;
    auto watch = [&](const CellSample& c, const auto&) {
        worst_overlap = std::max(worst_overlap, c.report.max_overlap);
        streak = c.report.solve.converged ? 0 : streak + 1;
        worst_streak = std::max(worst_streak, streak);
    };
    try {
        cell.shear_to(s.strain, [] { return true; }, watch, RunGuard(g));
    } catch (const Error& e) {
        what = e.what();
    }
    INFO(what << " (worst overlap " << worst_overlap << ", longest unconverged streak " << worst_streak << ")");
    if (what.empty()) {  // it ran through: then it stayed within both bounds
        CHECK(worst_overlap <= g.max_overlap);
        CHECK(worst_streak < g.max_unconverged_steps);
    } else {  // the guard stopped it: naming the step, and a bound that was in fact crossed
        CHECK(what.rfind("step ", 0) == 0);
        const bool overlap = what.find("beyond the bound") != std::string::npos;
        const bool cap = what.find("iteration cap") != std::string::npos;
        CHECK((overlap || cap));
        if (overlap) CHECK(worst_overlap > g.max_overlap);
        if (cap) CHECK(worst_streak >= g.max_unconverged_steps);
    }
}

TEST_CASE("Strip NLGS: the blocks partition the contacts and 1 and 2 threads give the same bits", "[solver][parallel]") {
    // a sheared cell's contacts, scheduled on the strips its width allows
    ShearCellSettings s;
    s.particles = 300;
    s.strain = 0.01;
    s.max_iterations = 300;  // the schedule and the bits need a sheared state, not a converged one
    ShearCell<Disk, Coulomb> cell(s, Coulomb(0.4));
    cell.compact();
    cell.start_shear();
    cell.shear_to(s.strain, [] { return true; });
    const auto& sys = cell.system();
    const auto& pairs = cell.stepper().pair_contacts();
    const auto& walls = cell.stepper().wall_contacts();
    const double reach = 2.0 * 1.2 + 0.02;
    const int strips = strip_count(sys.box.width, reach);
    INFO("width " << sys.box.width << ", strips " << strips);
    REQUIRE(strips >= 4);
    CHECK(strips % 4 == 0);
    CHECK(sys.box.width / strips > reach);
    CHECK(sys.box.width / (strips + 4) <= reach);  // the largest multiple of 4 that fits
    CHECK(strip_count(3.9 * reach, reach) == 0);
    CHECK(strip_count(1000.0 * reach, reach) == 64);
    const auto sched = strip_schedule(strips, std::span<const Pose>(sys.pose), std::span<const BodyMotion>(sys.motion),
                                      sys.box, pairs, walls);
    REQUIRE(sched.usable());
    CHECK(sched.block_count(0) == static_cast<std::size_t>(strips / 2));
    CHECK(sched.block_count(1) == static_cast<std::size_t>(strips / 2));
    CHECK(sched.block_count(2) == 1);  // the free top wall
    std::size_t listed = 0;
    for (const auto& phase : sched.blocks)
        for (const auto& block : phase)
            for (const auto& group : block) listed += group.size();
    for (const auto& group : sched.serial) listed += group.size();
    CHECK(listed == pairs.size() + walls.size());     // every contact exactly once
    CHECK(sched.serial[0].empty());                   // no pair contact spans more than two strips
    CHECK(sched.serial[1].empty());                   // no particle touches both walls
    // the fixed bottom wall's contacts go with their particle's strip, the free top wall's to its block
    const std::uint32_t bottom = sys.wall_body(0), top = sys.wall_body(1);
    REQUIRE(sched.fixed[bottom]);
    REQUIRE_FALSE(sched.fixed[top]);
    std::size_t bottom_in_phase0 = 0;
    for (const auto& block : sched.blocks[0])
        for (auto c : block[1]) bottom_in_phase0 += walls.rows[c].j == bottom;
    std::size_t on_bottom = 0;
    for (const auto& r : walls.rows) on_bottom += r.j == bottom;
    CHECK(bottom_in_phase0 == on_bottom);
    CHECK(sched.blocks[2][0][1].size() == walls.size() - on_bottom);
    // no two blocks of one phase write a body (a fixed wall is never written: each block has a copy)
    for (int p = 0; p < StripSchedule::phases; ++p) {
        std::vector<int> owner(sys.motion.size(), -1);
        for (std::size_t k = 0; k < sched.block_count(p); ++k) {
            auto claim = [&](std::uint32_t b) {
                if (sched.fixed[b]) return;
                REQUIRE((owner[b] == -1 || owner[b] == static_cast<int>(k)));
                owner[b] = static_cast<int>(k);
            };
            for (auto c : sched.blocks[p][k][0]) {
                claim(pairs.rows[c].i);
                claim(pairs.rows[c].j);
            }
            for (auto c : sched.blocks[p][k][1]) {
                claim(walls.rows[c].i);
                claim(walls.rows[c].j);
            }
        }
    }
    // the bits of a solve: velocities and every impulse
    auto bits = [](const auto& m, const auto& p, const auto& w) {
        std::uint64_t h = fnv1a(m.data(), m.size() * sizeof(BodyMotion), fnv1a_basis);
        for (const auto& row : p.rows) h = fnv1a(row.R.data(), sizeof row.R, h);
        for (const auto& row : w.rows) h = fnv1a(row.R.data(), sizeof row.R, h);
        return h;
    };
    // one solve from the same state on 1, 2 and 3 threads: the same impulses and velocities, bit for bit
    auto solve = [&](int threads, const StripSchedule& schedule) {
        auto p = pairs;
        auto w = walls;
        auto m = sys.motion;
        NlgsSettings ns;
        ns.max_iterations = 50;
        const NlgsResult r = strip_nlgs(schedule, threads, std::span<BodyMotion>(m), ns, p, w);
        return std::make_pair(r.iterations, bits(m, p, w));
    };
    CHECK(solve(1, sched) == solve(2, sched));
    CHECK(solve(1, sched) == solve(3, sched));
    // the velocities laid out strip by strip from the bottom up: a permutation of the particles; the
    // layout moves memory, not arithmetic, so the particles' own order gives the same bits
    REQUIRE(sched.strip_order.size() == sys.pose.size());
    std::vector<char> seen(sys.pose.size(), 0);
    for (std::size_t k = 0; k < sched.strip_order.size(); ++k) {
        const std::uint32_t b = sched.strip_order[k];
        REQUIRE(b < seen.size());
        CHECK_FALSE(seen[b]);
        seen[b] = 1;
        if (k == 0) continue;
        const std::uint32_t a = sched.strip_order[k - 1];
        CHECK((sched.body_strip[a] < sched.body_strip[b] ||
               (sched.body_strip[a] == sched.body_strip[b] && sys.pose[a].x.y() <= sys.pose[b].x.y())));
    }
    StripSchedule unordered = sched;
    unordered.strip_order.clear();
    CHECK(solve(1, unordered) == solve(1, sched));
    CHECK(solve(2, unordered) == solve(2, sched));
    // the same shear with 1 and 2 threads: the same trajectory, bit for bit
    auto shear = [&](int threads) {
        ShearCellSettings t = s;
        t.threads = threads;
        t.strain = 0.02;
        ShearCell<Disk, Coulomb> c(t, Coulomb(0.4));
        c.compact();
        c.start_shear();
        double iterations = 0.0, converged = 0.0, error = 0.0;
        int steps = 0;
        c.shear_to(t.strain, [] { return true; }, [&](const CellSample& x, const auto&) {
            iterations += x.report.solve.iterations;
            converged += x.report.solve.converged;
            error = std::max(error, x.report.natural_map_error);
            ++steps;
        });
        return std::make_tuple(iterations / steps, converged / steps, error, state_hash(c.system()));
    };
    const auto [i1, c1, e1, h1] = shear(1);
    const auto [i2, c2, e2, h2] = shear(2);
    INFO("iterations per step: 1 thread " << i1 << ", 2 threads " << i2 << "; worst error " << e1 << ", " << e2);
    CHECK(h1 == h2);  // the schedule is the scene's: the thread count changes nothing
    CHECK(i1 == i2);
    CHECK(c1 == c2);
    CHECK(e1 == e2);
    auto cold_start = [](auto& group, auto& m) {  // the step's velocities without its impulses, and no warm start
        for (auto& row : group.rows) {
            auto minus = row.R;
            for (double& x : minus) x = -x;
            detail::apply_impulse(row, minus, m[row.i], m[row.j]);
            row.R = {};
        }
    };
    // from the same cold state, the strips keep Gauss-Seidel's convergence against one sweep in contact order
    // (from the step's own warm start the strips, which solved it, need 3 sweeps: no comparison)
    auto iterations_to_tolerance = [&](bool on_strips) {
        auto p = pairs;
        auto w = walls;
        auto m = sys.motion;
        cold_start(p, m);
        cold_start(w, m);
        NlgsSettings ns;
        ns.max_iterations = 5000;
        const NlgsResult r = on_strips ? strip_nlgs(sched, 2, std::span<BodyMotion>(m), ns, p, w)
                                       : nlgs(std::span<BodyMotion>(m), ns, p, w);
        CHECK(r.converged);
        return r.iterations;
    };
    const int on_strips = iterations_to_tolerance(true), in_order = iterations_to_tolerance(false);
    INFO("iterations from one state: strips " << on_strips << ", contact order " << in_order);
    CHECK(on_strips < 1.5 * in_order);
    // testing convergence on the last two sweeps of every k (NlgsSettings::check_every), from the same cold state:
    // the sweeps are those of the every-sweep test (the norms feed nothing back), so the bits and the norms of
    // the stopping sweep are those of as many sweeps made without a stop; the stop is the first tested sweep
    // that meets the tolerance, not before the every-sweep test's; the cap's sweep is tested; any thread count
    // a solve from the step's state with its impulses taken out (a cold start: hundreds of sweeps on either
    // sweep order), in contact order or on the strips; its result and the bits it ends with
    auto solve_cold = [&](const NlgsSettings& ns, bool on_strips, int threads) {
        auto p = pairs;
        auto w = walls;
        auto m = sys.motion;
        cold_start(p, m);
        cold_start(w, m);
        const NlgsResult r = on_strips ? strip_nlgs(sched, threads, std::span<BodyMotion>(m), ns, p, w)
                                       : nlgs(std::span<BodyMotion>(m), ns, p, w);
        return std::pair{r, bits(m, p, w)};
    };
    auto capped = [](int cap, double tolerance) {  // the NLGS settings of a cap and a tolerance
        NlgsSettings ns;
        ns.max_iterations = cap;
        ns.tolerance = tolerance;
        return ns;
    };
    for (const bool strips : {false, true}) {
        auto solve_from_state = [&](int check_every, int threads, double tolerance, int cap) {
            NlgsSettings ns = capped(cap, tolerance);
            ns.check_every = check_every;
            return solve_cold(ns, strips, threads);
        };
        const double tol = NlgsSettings{}.tolerance;
        auto met = [&](const NlgsResult& r) { return r.quad < tol && r.maxm < 16.0 * tol; };
        const auto every = solve_from_state(1, 1, tol, 5000);
        REQUIRE(every.first.converged);
        for (const int k : {4, 7}) {  // even and odd
            const auto tested = solve_from_state(k, 1, tol, 5000);
            const int n = tested.first.iterations;
            INFO((strips ? "strips" : "contact order") << ", k = " << k << ": every sweep tested " << every.first.iterations
                 << " sweeps, the last two of every k " << n);
            REQUIRE(tested.first.converged);
            CHECK((n % k == 0 || n % k == k - 1));  // a tested sweep: the last or the one before it of a block
            CHECK(n >= every.first.iterations);
            CHECK(n <= every.first.iterations + k);  // this state's norms fall steadily: no long detour
            const auto untested = solve_from_state(1, 1, 1e-300, n);  // as many sweeps, no stop
            CHECK(untested.second == tested.second);
            CHECK(untested.first.quad == tested.first.quad);
            CHECK(untested.first.maxm == tested.first.maxm);
            for (int j = every.first.iterations; j < n; ++j)  // no earlier tested sweep met the tolerance
                if (j % k == 0 || j % k == k - 1) CHECK_FALSE(met(solve_from_state(1, 1, 1e-300, j).first));
            if (strips) CHECK(solve_from_state(k, 2, tol, 5000).second == tested.second);
        }
        // the cap's sweep is tested whatever k: capped at the every-sweep test's stop, a k that would not
        // test that sweep stops there too
        const int stop = every.first.iterations;
        const int wide = (stop % 64 != 0 && stop % 64 != 63) ? 64 : 61;
        REQUIRE((stop % wide != 0 && stop % wide != wide - 1));  // k = 1's stop is not a tested sweep of `wide`
        const auto capped = solve_from_state(wide, 1, tol, stop);
        CHECK(capped.first.converged);
        CHECK(capped.first.quad == every.first.quad);
        CHECK(capped.second == every.second);
        const auto short_cap = solve_from_state(wide, 1, tol, stop - 1);  // its last sweep tested, not met
        CHECK_FALSE(short_cap.first.converged);
        CHECK(short_cap.first.quad == solve_from_state(1, 1, 1e-300, stop - 1).first.quad);
    }
    // the test per contact (NlgsSettings::normal_jump): the solve goes on past the norms' stop until no
    // contact's own update moves its normal velocity by the bound, on the sweeps of a solve without a stop
    // (the test feeds nothing back), in contact order and on the strips, 1 and 2 threads alike
    for (const bool strips : {false, true}) {
        auto solve = [&](double bound, double tolerance, int cap, int threads = 1) {
            NlgsSettings ns = capped(cap, tolerance);
            ns.normal_jump = bound;
            return solve_cold(ns, strips, threads);
        };
        const double tol = NlgsSettings{}.tolerance;
        const auto plain = solve(0.0, tol, 5000);
        REQUIRE(plain.first.converged);
        REQUIRE(plain.first.max_normal_jump > 0.0);
        const double bound = 0.7 * plain.first.max_normal_jump;
        const auto tight = solve(bound, tol, 5000);
        INFO((strips ? "strips" : "contact order") << ": the norms stop at " << plain.first.iterations
             << " sweeps (max dU_n " << plain.first.max_normal_jump << "), the bound " << bound << " at "
             << tight.first.iterations);
        REQUIRE(tight.first.converged);
        CHECK(tight.first.iterations > plain.first.iterations);
        CHECK(tight.first.max_normal_jump < bound);
        CHECK(tight.first.quad < tol);
        const auto untested = solve(0.0, 1e-300, tight.first.iterations);
        CHECK(untested.second == tight.second);
        CHECK(untested.first.max_normal_jump == tight.first.max_normal_jump);
        const auto before = solve(0.0, 1e-300, tight.first.iterations - 1);  // the sweep before: not met
        const NlgsResult& b = before.first;
        CHECK_FALSE((b.quad < tol && b.maxm < 16.0 * tol && b.max_normal_jump < bound));
        if (strips) CHECK(solve(bound, tol, 5000, 2).second == tight.second);
    }
    // skipping open contacts (NlgsSettings::skip_open), in contact order and on the strips: every sweep
    // updates or skips each row, fewer local solves, the same residual, the same bits on any thread count
    struct Solved {
        NlgsResult result;
        double error = 0.0;
        std::uint64_t hash = 0;
    };
    auto skipping = [&](int skip_open, int threads, bool strips, int check_every = 1) {
        auto p = pairs;
        auto w = walls;
        auto m = sys.motion;
        cold_start(p, m);
        cold_start(w, m);
        NlgsSettings ns;
        ns.max_iterations = 5000;
        ns.skip_open = skip_open;
        ns.check_every = check_every;
        Solved out;
        out.result = strips ? strip_nlgs(sched, threads, std::span<BodyMotion>(m), ns, p, w)
                            : nlgs(std::span<BodyMotion>(m), ns, p, w);
        REQUIRE(out.result.converged);
        REQUIRE(out.result.last_sweep_skipped == 0);  // a solve ends on a sweep of every contact
        REQUIRE(out.result.updates + out.result.skipped ==
                (p.size() + w.size()) * static_cast<std::size_t>(out.result.iterations));
        out.error = natural_map_error(std::span<const BodyMotion>(m), p, w);
        out.hash = bits(m, p, w);
        return out;
    };
    for (const bool strips : {false, true}) {
        const Solved plain = skipping(0, 1, strips), skipped = skipping(64, 1, strips);
        INFO((strips ? "strips" : "contact order") << ": updates " << plain.result.updates << " against "
             << skipped.result.updates << " (" << skipped.result.skipped << " skipped), natural-map error "
             << plain.error << " against " << skipped.error);
        CHECK(plain.result.skipped == 0);
        CHECK(skipped.result.skipped > 0);
        CHECK(skipped.result.updates < plain.result.updates);
        CHECK(skipped.error < 2.0 * plain.error);
        if (strips) {
            CHECK(skipping(64, 2, true).hash == skipped.hash);
            CHECK(skipping(64, 3, true).hash == skipped.hash);
        }
        // with the tolerance tested on two sweeps of every 8: still a stop on a full sweep (the lambda
        // requires it) that meets the tolerance, and the same bits on any thread count
        const Solved sparse = skipping(64, 1, strips, 8);
        INFO("skipping with check_every 8: " << sparse.result.iterations << " sweeps against " << skipped.result.iterations);
        CHECK(sparse.result.quad < NlgsSettings{}.tolerance);
        CHECK(sparse.result.maxm < 16.0 * NlgsSettings{}.tolerance);
        CHECK(sparse.error < 2.0 * plain.error);
        if (strips) CHECK(skipping(64, 2, true, 8).hash == sparse.hash);
    }
}
