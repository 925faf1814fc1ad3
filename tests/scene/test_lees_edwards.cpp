// The Lees–Edwards cell: a pair across the sliding boundary behaves as the
// same pair inside the cell, the x-momentum in the sheared frame is
// conserved, and a sheared cell holds sigma_yy at sigma_n with a linear mean
// velocity profile.
#include <catch2/catch.hpp>

#include <limits>
#include <memory>
#include <numeric>
#include <random>

#include "gouge/analysis/height_profiles.hpp"
#include "gouge/analysis/steady_state.hpp"
#include "gouge/core/hash.hpp"
#include "gouge/scene/packing.hpp"
#include "gouge/scene/cell_measures.hpp"
#include "gouge/scene/shear_cell.hpp"
#include "gouge/scene/state_hash.hpp"
#include "gouge/solver/parallel_nlgs.hpp"

using namespace gouge;

namespace {
constexpr double infinite = std::numeric_limits<double>::infinity();

StepSettings step_settings(double dt) {
    StepSettings st;
    st.dt = dt;
    st.alert = 0.05;
    st.overlap_correction = 0.05;
    st.nlgs.tolerance = 1e-12;
    st.nlgs.max_iterations = 10000;
    return st;
}
}  // namespace

TEST_CASE("Lees-Edwards: a pair across the sliding boundary equals the same pair inside the cell", "[scene][lees-edwards]") {
    const double L = 10.0, H = 10.0, rate = 0.1, shift = 3.0;
    // across: disk 0 near the top, disk 1 near the bottom, its image above at (2.1 + 3, 10.35)
    System<Disk> across;
    across.box = PeriodicBox{L};
    across.add_particle(Disk{0.38}, Pose{Vec2{5.0, 9.6}, 0.2}, 1.0, Vec2{0.2, -0.1}, 0.3);
    across.add_particle(Disk{0.38}, Pose{Vec2{2.1, 0.35}, 0.1}, 1.0, Vec2{-0.3, -0.4}, -0.2);
    across.add_lees_edwards(H, rate, infinite, 0.0);  // a fixed height
    across.lees_edwards->shift = shift;
    // inside: the same two disks, disk 1 where the image is, with the image's velocity
    const double V = rate * H;
    System<Disk> inside;
    inside.box = PeriodicBox{L};
    inside.add_particle(Disk{0.38}, Pose{Vec2{5.0, 9.6}, 0.2}, 1.0, Vec2{0.2, -0.1}, 0.3);
    inside.add_particle(Disk{0.38}, Pose{Vec2{5.1, 10.35}, 0.1}, 1.0, Vec2{-0.3 + V, -0.4}, -0.2);
    MoreauJean<Disk, RollingFriction, RoughWall> a(RollingFriction(0.4, 0.1), RoughWall{}, step_settings(0.01));
    MoreauJean<Disk, RollingFriction, RoughWall> b(RollingFriction(0.4, 0.1), RoughWall{}, step_settings(0.01));
    for (int k = 0; k < 3; ++k) {
        a.step(across);
        b.step(inside);
        REQUIRE(a.pair_contacts().size() == 1);
        REQUIRE(a.image_contacts().size() == 1);
        REQUIRE(b.pair_contacts().size() == 1);
        const auto &ra = a.pair_contacts().rows[0], &rb = b.pair_contacts().rows[0];
        CHECK(ra.nx == Approx(rb.nx).margin(1e-12));
        CHECK(ra.ny == Approx(rb.ny).margin(1e-12));
        CHECK(a.pair_contacts().gap[0] == Approx(b.pair_contacts().gap[0]).margin(1e-12));
        for (int q = 0; q < 3; ++q) CHECK(ra.R[q] == Approx(rb.R[q]).margin(1e-12));
        if (k == 0) CHECK(ra.R[0] > 0.0);  // they collide, then separate
        const auto &m0 = across.motion[0], &m1 = across.motion[1];
        CHECK(m0.vx == Approx(inside.motion[0].vx).margin(1e-12));
        CHECK(m0.vy == Approx(inside.motion[0].vy).margin(1e-12));
        CHECK(m0.w == Approx(inside.motion[0].w).margin(1e-12));
        CHECK(m1.vx + V == Approx(inside.motion[1].vx).margin(1e-12));
        CHECK(m1.vy == Approx(inside.motion[1].vy).margin(1e-12));
        CHECK(m1.w == Approx(inside.motion[1].w).margin(1e-12));
        // the positions stay images of each other
        const Vec2 image = across.pose[1].x + Vec2{across.lees_edwards->shift, H};
        CHECK(across.box.minimum_image(image - inside.pose[1].x).norm() < 1e-12);
    }
}

TEST_CASE("Lees-Edwards: the height of finite mass takes the impulses across the boundary", "[scene][lees-edwards]") {
    // M (dH/dt after - before) = h load - sum of the y impulses on the particles below the boundary
    System<Disk> sys;
    sys.box = PeriodicBox{10.0};
    sys.add_particle(Disk{0.38}, Pose{Vec2{5.0, 9.6}, 0.2}, 1.0, Vec2{0.2, -0.1}, 0.3);
    sys.add_particle(Disk{0.38}, Pose{Vec2{2.1, 0.35}, 0.1}, 1.0, Vec2{-0.3, -0.4}, -0.2);
    const double M = 2.0, load = -0.5, h = 0.01;
    sys.add_lees_edwards(10.0, 0.1, M, load);
    sys.lees_edwards->shift = 3.0;
    MoreauJean<Disk, RollingFriction, RoughWall> stepper(RollingFriction(0.4, 0.1), RoughWall{}, step_settings(h));
    const double before = sys.motion[sys.lees_edwards->body].vy;
    const auto report = stepper.step(sys);
    REQUIRE(stepper.image_contacts().size() == 1);
    double py = 0.0;
    for (const auto& r : stepper.image_contacts().rows) py += r.ny * r.R[0] + r.nx * r.R[1];
    CHECK(py != 0.0);
    const double after = sys.motion[sys.lees_edwards->body].vy;
    CHECK(M * (after - before) == Approx(h * load - py).margin(1e-13));
    // and the contact law holds at the image's velocity, height included
    CHECK(report.solve.converged);
    CHECK(report.natural_map_error < 1e-10);
    // the particles' momentum is the contact's to exchange: equal and opposite
    CHECK(sys.mass[0] * (sys.motion[0].vy + 0.1) + sys.mass[1] * (sys.motion[1].vy + 0.4) == Approx(0.0).margin(1e-13));
}

TEST_CASE("Lees-Edwards: the x-momentum in the sheared frame is conserved through contacts and wraps", "[scene][lees-edwards]") {
    // a dense random gas of disks sheared at a fixed height: sum m (v_x - rate y) and sum m v_y
    // change only by round-off, though particles cross the sliding boundary
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> size(0.7, 1.3), u(-1.0, 1.0);
    std::vector<double> d(150);
    for (double& x : d) x = size(rng);
    double H = 0.0;
    const double L = 12.0, rate = 0.05;
    const auto centre = random_placement(d, L, 0.55, rng, H);
    System<Disk> sys;
    sys.box = PeriodicBox{L};
    for (std::size_t k = 0; k < d.size(); ++k)
        sys.add_particle(Disk::from_diameter(d[k]), Pose{centre[k], 0.0}, 1.0,
                         Vec2{rate * (centre[k].y() - 0.5 * H) + 0.05 * u(rng), 0.05 * u(rng)}, 0.1 * u(rng));
    double py0 = 0.0;
    for (std::size_t i = 0; i < sys.particle_count(); ++i) py0 += sys.mass[i] * sys.motion[i].vy;
    for (std::size_t i = 0; i < sys.particle_count(); ++i) sys.motion[i].vy -= py0 / (sys.mass[i] * 150.0);
    sys.add_lees_edwards(H, rate, infinite, 0.0);
    auto momenta = [&](double& px, double& py, double& scale) {
        px = py = scale = 0.0;
        for (std::size_t i = 0; i < sys.particle_count(); ++i) {
            px += sys.mass[i] * (sys.motion[i].vx - rate * sys.pose[i].x.y());
            py += sys.mass[i] * sys.motion[i].vy;
            scale += sys.mass[i] * (std::abs(sys.motion[i].vx) + rate * H);
        }
    };
    StepSettings st = step_settings(0.5);
    st.nlgs.tolerance = 1e-6;
    MoreauJean<Disk, Coulomb, RoughWall> stepper(Coulomb(0.4), RoughWall{}, st);
    double px0 = 0.0, py = 0.0, scale = 0.0;
    momenta(px0, py, scale);
    std::size_t crossings = 0, image_contacts = 0;
    for (int k = 0; k < 400; ++k) {
        std::vector<double> y_before(sys.particle_count());
        for (std::size_t i = 0; i < y_before.size(); ++i) y_before[i] = sys.pose[i].x.y();
        stepper.step(sys);
        for (std::size_t i = 0; i < y_before.size(); ++i) crossings += std::abs(sys.pose[i].x.y() - y_before[i]) > 0.5 * H;
        image_contacts += stepper.image_contacts().size();
        double px = 0.0;
        momenta(px, py, scale);
        REQUIRE(px == Approx(px0).margin(1e-12 * scale));
        REQUIRE(std::abs(py) < 1e-12 * scale);
    }
    CHECK(crossings > 10);
    CHECK(image_contacts > 100);
}

TEST_CASE("Lees-Edwards cell: sigma_yy held at sigma_n, sigma_xy = the traction across y = H, a linear profile", "[scene][lees-edwards]") {
    ShearCellSettings s;
    s.particles = 200;
#ifdef GOUGE_SANITIZED
    s.strain = 0.25;  // under the sanitizers: the same code paths, too short for the statistics below
#else
    s.strain = 2.2;
#endif
    s.strain_per_step = 4e-4;  // a coarser step buys the longer average at about the old cost
    s.seed = 2;
    s.lees_edwards = true;
    ShearCell<Disk, Coulomb> cell(s, Coulomb(0.4));
    cell.compact();
    REQUIRE(cell.compacted());
    cell.start_shear();
    HeightProfiles profiles(6);  // classes of about 2.5 d
    std::vector<double> g, syy, sxy, traction, nu;
    while (cell.strain() < s.strain) {
        const auto c = cell.step();
        if (c.strain < 0.2) continue;
        const auto m = measure(cell);
        g.push_back(c.strain);
        syy.push_back(m.stress.yy);
        sxy.push_back(m.stress.xy);
        traction.push_back(m.wall_sxy);
        nu.push_back(m.solid_fraction);
        profiles.add(cell.system(), 0.0, cell.thickness(), cell.width(), cell.shear_rate() * cell.thickness(),
                     cell.shear_rate(), true);
    }
#ifdef GOUGE_SANITIZED
    CHECK(std::isfinite(statistics_from(g, syy, 0.0).mean));
    return;
#endif
    const auto m_syy = statistics_from(g, syy, 0.0), m_sxy = statistics_from(g, sxy, 0.0);
    const auto m_tr = statistics_from(g, traction, 0.0);
    INFO("sigma_yy " << m_syy.mean << " +- " << m_syy.sem << ", sigma_xy " << m_sxy.mean << ", traction " << m_tr.mean);
    CHECK(std::abs(m_syy.mean - s.pressure) < 3.0 * m_syy.sem + 0.01);
    CHECK(m_sxy.mean == Approx(m_tr.mean).epsilon(0.02));
    CHECK(m_sxy.mean / m_syy.mean < -0.15);  // a frictional packing resists shear
    // the mean velocity profile: linear, v_x / V = xi - 1/2, R^2 >= 0.99. The local shear rate
    // wanders, and a longer average is straighter: R^2 was 0.985 over [0.2, 1] at dgamma 2e-4 and
    // is 0.9966 over [0.2, 2.2] at 4e-4 (1000 disks over [3, 6]: 0.9990, docs/accuracy.md)
    const auto rows = profiles.rows();
    double sx = 0, sy = 0, sxx = 0, sxy2 = 0, syy2 = 0;
    for (const auto& r : rows) sx += r.xi, sy += r.vx_over_v, sxx += r.xi * r.xi, sxy2 += r.xi * r.vx_over_v;
    const double n = static_cast<double>(rows.size());
    const double slope = (sxy2 - sx * sy / n) / (sxx - sx * sx / n), icpt = (sy - slope * sx) / n;
    double ss_res = 0.0, ss_tot = 0.0;
    for (const auto& r : rows) {
        ss_res += std::pow(r.vx_over_v - (icpt + slope * r.xi), 2);
        ss_tot += std::pow(r.vx_over_v - sy / n, 2);
        syy2 += r.solid_fraction;
    }
    INFO("slope " << slope << " R2 " << 1.0 - ss_res / ss_tot);
    CHECK(1.0 - ss_res / ss_tot >= 0.99);
    CHECK(slope == Approx(1.0).epsilon(0.15));
    // the images' parts fill the end classes: the classes' mean ν is the cell's (equal widths).
    // A class's ν is Σ_t area / Σ_t class area, and the height varies, so the cell's
    // counterpart is the harmonic mean of its ν(t) = A / (L H(t)).
    const double inverse_sum = std::accumulate(nu.begin(), nu.end(), 0.0, [](double a, double x) { return a + 1.0 / x; });
    CHECK(syy2 / n == Approx(static_cast<double>(nu.size()) / inverse_sum).epsilon(1e-9));
}

TEST_CASE("Lees-Edwards cell on strips: rows across the boundary swept after them and the same bits on 1 and 2 threads", "[scene][lees-edwards][parallel]") {
    ShearCellSettings s;
    s.particles = 300;
    s.seed = 3;
    s.lees_edwards = true;
    s.check_every = 1;  // the state whose two solves below agree to 0.11 % (with --check-every 16: 0.34 %, another state)
    s.alert_sweep = 0.0;  // and the fixed alert's (the default swept alert's state: 1.2 %; a frictional step's
                          // solution need not be unique, so how close two solves come depends on the state;
                          // the default's 1 and 2 threads: the determinism.lees_edwards_2_threads test)
    auto shear = [&](int threads, double strain) {
        ShearCellSettings t = s;
        t.threads = threads;
        t.strain = strain;
        auto cell = std::make_unique<ShearCell<Disk, Coulomb>>(t, Coulomb(0.4));
        cell->compact();
        cell->start_shear();
        cell->shear_to(t.strain, [] { return true; });
        return cell;
    };
    const auto one = shear(1, 0.02), two = shear(2, 0.02);
    CHECK(state_hash(one->system()) == state_hash(two->system()));
    // the cell is wide enough for strips, and it has rows across its sliding boundary
    const auto& sys = one->system();
    const auto& step = one->stepper();
    REQUIRE(strip_count(sys.box.width, 2.0 * 1.2 + 0.02) >= 4);
    REQUIRE(step.image_contacts().size() > 0);
    // from the free velocities of the same state, the strip sweep and the sweep in contact
    // order each solve the step's problem (a frictional one need not have a unique solution):
    // both converge, their natural-map errors are of the tolerance's order, and the normal
    // impulse across the boundary (the height's load, which holds sigma_yy) agrees to 0.2 %
    const auto& pairs = step.pair_contacts();
    ContactGroup<Coulomb> inside, across = step.image_contacts();
    for (std::size_t k = 0; k < pairs.size() - across.size(); ++k) inside.rows.push_back(pairs.rows[k]);
    ContactGroup<Coulomb> walls;
    const StripSchedule sched = strip_schedule(strip_count(sys.box.width, 2.0 * 1.2 + 0.02), std::span<const Pose>(sys.pose),
                                               std::span<const BodyMotion>(sys.motion), sys.box, inside, walls);
    REQUIRE(sched.usable());
    NlgsSettings ns;
    ns.check_every = 1;
    ns.tolerance = 2e-5;  // the finest of docs/accuracy.md
    ns.max_iterations = 20000;
    const std::uint32_t height = sys.lees_edwards->body;
    auto solve = [&](bool on_strips, int threads, int check_every = 1, int cap = 0) {
        NlgsSettings nk = ns;
        nk.check_every = check_every;
        if (cap > 0) {  // this many sweeps and no stop
            nk.max_iterations = cap;
            nk.tolerance = 1e-300;
        }
        auto p = inside;
        auto a = across;
        auto w = walls;
        auto m = sys.motion;
        // back to the free velocities: every impulse taken out, the solve starts from zero
        auto minus = [](LocalVector<2> r) { return LocalVector<2>{-r[0], -r[1]}; };
        for (auto& row : p.rows) {
            detail::apply_impulse(row, minus(row.R), m[row.i], m[row.j]);
            row.R = {};
        }
        for (auto& row : a.rows) {
            detail::apply_image_impulse(row, minus(row.R), m[row.i], m[row.j], m[height]);
            row.R = {};
        }
        ImageContacts<Coulomb> images{a, height};
        const NlgsResult r = on_strips ? strip_nlgs(sched, threads, std::span<BodyMotion>(m), nk, images, p, w)
                                       : nlgs(std::span<BodyMotion>(m), nk, p, w, images);
        CHECK(r.converged == (cap == 0));
        const double error = natural_map_error(std::span<const BodyMotion>(m), p, w, images);
        double normal = 0.0;
        for (const auto& row : a.rows) normal += row.R[0];
        return std::make_tuple(normal, error, r.iterations,
                               fnv1a(m.data(), m.size() * sizeof(BodyMotion), fnv1a_basis));
    };
    const auto [n1, e1, i1, h1] = solve(true, 1);
    const auto [n2, e2, i2, h2] = solve(true, 2);
    const auto [n0, e0, i0, h0] = solve(false, 1);
    CHECK(h1 == h2);
    CHECK(i1 == i2);
    INFO("normal impulse across the boundary: strips " << n1 << ", contact order " << n0 << "; natural-map error "
                                                        << e1 << ", " << e0 << "; iterations " << i1 << ", " << i0);
    CHECK(e1 < 1e-4);
    CHECK(e0 < 1e-4);
    CHECK(n1 == Approx(n0).epsilon(0.002));  // 0.11 % apart here
    // the tolerance tested on two sweeps of every 8 (NlgsSettings::check_every), the serial block and the
    // images included: the stop on a tested sweep at or after k = 1's, the bits of as many untested sweeps,
    // the same on 2 threads
    for (const bool on_strips : {true, false}) {
        const int every = on_strips ? i1 : i0;
        const auto [n8, e8, i8, h8] = solve(on_strips, 1, 8);
        INFO((on_strips ? "strips" : "contact order") << ": " << every << " sweeps testing every one, " << i8
             << " testing two of every 8");
        CHECK((i8 % 8 == 0 || i8 % 8 == 7));
        CHECK(i8 >= every);
        CHECK(std::get<3>(solve(on_strips, 1, 1, i8)) == h8);
        if (on_strips) CHECK(std::get<3>(solve(true, 2, 8)) == h8);
    }
}
