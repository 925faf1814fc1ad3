// Closed-form single-body and few-body checks of the Moreau–Jean/NLGS stepper.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "gouge/law/coulomb.hpp"
#include "gouge/law/rolling_friction.hpp"
#include "gouge/law/rough_wall.hpp"
#include "gouge/solver/moreau_jean.hpp"
#include "gouge/shape/regular_polygon.hpp"

using namespace gouge;

namespace {

StepSettings tight(double dt) {
    StepSettings s;
    s.dt = dt;
    s.alert = 0.05;
    s.overlap_correction = 0.0;  // the closed forms below are for the gap term max(g, 0)/h
    s.nlgs.tolerance = 1e-13;
    s.nlgs.max_iterations = 200000;
    return s;
}

// One disk of radius 0.5 resting on a fixed floor y = 0.
System<Disk> disk_on_floor(Vec2 gravity) {
    System<Disk> sys;
    sys.add_particle(Disk{0.5}, Pose{{0.0, 0.5}, 0.0});
    sys.add_wall(HorizontalWall{0.0, 1.0, 0.0});
    sys.gravity = gravity;
    return sys;
}

double kinetic_energy(const System<Disk>& s) {
    double e = 0.0;
    for (std::size_t i = 0; i < s.particle_count(); ++i) {
        const auto& m = s.motion[i];
        e += 0.5 * s.mass[i] * (m.vx * m.vx + m.vy * m.vy) + 0.5 * m.w * m.w / m.inv_inertia;
    }
    return e;
}

}  // namespace

TEST_CASE("Disk on an incline with rolling prevented: sticks iff tan(angle) <= mu_s", "[solver][closed-form]") {
    const double mu = 0.4, g = 9.81, h = 1e-3;
    for (double ratio : {0.2, 0.6, 0.98, 1.02, 1.5, 3.0}) {
        const double alpha = std::atan(ratio * mu);
        auto sys = disk_on_floor({g * std::sin(alpha), -g * std::cos(alpha)});
        MoreauJean<Disk, Coulomb, RollingFriction> stepper(Coulomb(mu), RollingFriction(mu, 1e6), tight(h));
        for (int k = 0; k < 50; ++k) stepper.step(sys);
        const double v50 = sys.motion[0].vx;
        for (int k = 0; k < 50; ++k) stepper.step(sys);
        const double a = (sys.motion[0].vx - v50) / (50 * h);
        INFO("tan(angle)/mu = " << ratio);
        CHECK(std::abs(sys.motion[0].w) < 1e-9);  // rolling prevented
        CHECK(std::abs(sys.motion[0].vy) < 1e-12);
        if (ratio <= 1.0) {
            CHECK(std::abs(sys.motion[0].vx) < 1e-12);
        } else {
            const double expected = g * (std::sin(alpha) - mu * std::cos(alpha));
            CHECK(a == Approx(expected).epsilon(1e-6));
        }
    }
}

TEST_CASE("Disk pushed on a plane: no rolling while T < 2 mu_r N, predicted acceleration beyond", "[solver][closed-form]") {
    const double mu_r = 0.1, N = 2.0, h = 1e-3;
    const double m = Disk{0.5}.area();  // density 1
    for (double ratio : {0.5, 0.95, 1.05, 2.0, 4.0}) {
        const double T = ratio * 2.0 * mu_r * N;
        auto sys = disk_on_floor({T / m, -N / m});
        // sliding prevented (mu_s = 10); the rolling arm of a wall contact is the diameter
        MoreauJean<Disk, Coulomb, RollingFriction> stepper(Coulomb(0.4), RollingFriction(10.0, mu_r), tight(h));
        for (int k = 0; k < 50; ++k) stepper.step(sys);
        const double v50 = sys.motion[0].vx;
        for (int k = 0; k < 50; ++k) stepper.step(sys);
        const double a = (sys.motion[0].vx - v50) / (50 * h);
        INFO("T / (2 mu_r N) = " << ratio);
        CHECK(std::abs(sys.motion[0].vy) < 1e-12);
        if (ratio < 1.0) {
            CHECK(std::abs(sys.motion[0].vx) < 1e-12);
            CHECK(std::abs(sys.motion[0].w) < 1e-12);
        } else {
            // m a = T − F, I a / R = F R − M, M = mu_r (2R) N  =>  a = (T − 2 mu_r N) / (m + I/R²)
            const double expected = (T - 2.0 * mu_r * N) / (1.5 * m);
            CHECK(a == Approx(expected).epsilon(1e-6));
            CHECK(sys.motion[0].w == Approx(-sys.motion[0].vx / 0.5).epsilon(1e-9));  // rolls, no slip
            const auto& c = stepper.wall_contacts().rows.at(0);
            CHECK(std::abs(c.R[2]) / h == Approx(2.0 * 0.5 * mu_r * N).epsilon(1e-9));  // |m| = M_max
        }
    }
}

TEST_CASE("Vertical stack of disks under gravity: contact forces equal the weight above", "[solver][closed-form]") {
    const double g = 1.0, h = 1e-2;
    const std::vector<double> radius{0.7, 0.4, 0.55, 0.3, 0.65, 0.5, 0.45, 0.6};
    System<Disk> sys;
    double y = 0.0;
    for (double r : radius) {
        sys.add_particle(Disk{r}, Pose{{0.0, y + r}, 0.0});
        y += 2 * r;
    }
    sys.add_wall(HorizontalWall{0.0, 1.0, 0.0});
    sys.gravity = {0.0, -g};
    StepSettings settings = tight(h);
    settings.nlgs.conjugate_gradient = GENERATE(false, true);  // plain and NNCG-accelerated sweeps: the same forces
    settings.nlgs.relaxation = GENERATE(1.0, 0.7, 1.5);       // under- and over-relaxed updates: the same forces
    INFO("conjugate gradient " << settings.nlgs.conjugate_gradient << ", relaxation " << settings.nlgs.relaxation);
    MoreauJean<Disk, Coulomb, RoughWall> stepper(Coulomb(0.4), RoughWall{}, settings);
    for (int k = 0; k < 5; ++k) {
        const auto rep = stepper.step(sys);
        REQUIRE(rep.solve.converged);
    }
    const auto& pairs = stepper.pair_contacts();
    REQUIRE(pairs.size() == radius.size() - 1);
    for (const auto& r : pairs.rows) {
        const std::uint32_t upper = std::max(r.i, r.j);
        double above = 0.0;
        for (std::size_t k = upper; k < radius.size(); ++k) above += sys.mass[k] * g;
        CHECK(r.R[0] / h == Approx(above).epsilon(1e-8));
        CHECK(std::abs(r.R[1]) < 1e-12);
    }
    double total = 0.0;
    for (double m : sys.mass) total += m * g;
    CHECK(stepper.wall_contacts().rows.at(0).R[0] / h == Approx(total).epsilon(1e-8));
}

TEST_CASE("Periodic boundary: a pair straddling x = L collides as an interior pair", "[solver][periodic]") {
    auto make = [](double shift) {
        System<Disk> sys;
        sys.box = PeriodicBox{10.0};
        sys.add_particle(Disk{0.5}, Pose{{sys.box.wrap(9.7 + shift), 1.0}, 0.0}, 1.0, {0.4, 0.05}, 0.3);
        sys.add_particle(Disk{0.3}, Pose{{sys.box.wrap(0.52 + shift), 1.2}, 0.0}, 1.0, {-0.3, 0.0}, -0.1);
        return sys;
    };
    auto a = make(0.0), b = make(5.0);  // a straddles x = L, b is the same pair inside
    StepSettings st = tight(0.01);
    st.alert = 0.1;
    MoreauJean<Disk, RollingFriction, RoughWall> sa(RollingFriction(0.4, 0.05), RoughWall{}, st);
    MoreauJean<Disk, RollingFriction, RoughWall> sb(RollingFriction(0.4, 0.05), RoughWall{}, st);
    std::size_t contact_steps = 0;
    for (int k = 0; k < 60; ++k) {
        const auto ra = sa.step(a);
        const auto rb = sb.step(b);
        REQUIRE(ra.pair_contacts == rb.pair_contacts);
        contact_steps += ra.active_contacts;
    }
    CHECK(contact_steps > 0);  // they did collide
    for (std::size_t i = 0; i < 2; ++i) {
        CHECK(a.motion[i].vx == Approx(b.motion[i].vx).margin(1e-12));
        CHECK(a.motion[i].vy == Approx(b.motion[i].vy).margin(1e-12));
        CHECK(a.motion[i].w == Approx(b.motion[i].w).margin(1e-12));
        const Vec2 d = a.box.minimum_image(a.pose[i].x - Vec2(b.pose[i].x.x() - 5.0, b.pose[i].x.y()));
        CHECK(d.norm() < 1e-12);
    }
}

TEST_CASE("Momentum is kept and no energy is gained in a periodic box without walls", "[solver][conservation]") {
    for (int law = 0; law < 2; ++law) {
        System<Disk> sys;
        sys.box = PeriodicBox{12.0};
        std::mt19937_64 rng(42);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        int placed = 0;
        for (int k = 0; k < 4000 && placed < 60; ++k) {
            const Vec2 c(6.0 + 6.0 * u(rng), 6.0 + 6.0 * u(rng));
            const double r = 0.3 + 0.2 * std::abs(u(rng));
            bool free = true;
            for (std::size_t i = 0; i < sys.particle_count(); ++i)
                free &= sys.box.minimum_image(c - sys.pose[i].x).norm() > r + sys.shape[i].radius + 0.01;
            if (!free) continue;
            sys.add_particle(Disk{r}, Pose{c, 0.0}, 1.0, {u(rng), u(rng)}, 2.0 * u(rng));
            ++placed;
        }
        auto momentum = [&] {
            Vec2 p(0, 0);
            for (std::size_t i = 0; i < sys.particle_count(); ++i)
                p += sys.mass[i] * Vec2(sys.motion[i].vx, sys.motion[i].vy);
            return p;
        };
        double scale = 0.0;
        for (std::size_t i = 0; i < sys.particle_count(); ++i)
            scale += sys.mass[i] * std::hypot(sys.motion[i].vx, sys.motion[i].vy);
        const Vec2 p0 = momentum();
        double e = kinetic_energy(sys);
        const double e0 = e;
        StepSettings st = tight(0.005);
        st.nlgs.tolerance = 1e-12;
        MoreauJean<Disk, Coulomb, RoughWall> coulomb(Coulomb(0.4), RoughWall{}, st);
        MoreauJean<Disk, RollingFriction, RoughWall> rolling(RollingFriction(0.4, 0.1), RoughWall{}, st);
        std::size_t collisions = 0;
        for (int k = 0; k < 400; ++k) {
            const auto rep = law == 0 ? coulomb.step(sys) : rolling.step(sys);
            collisions += rep.active_contacts;
            const double e1 = kinetic_energy(sys);
            INFO("law " << law << " step " << k);
            REQUIRE(e1 <= e * (1.0 + 1e-9));
            e = e1;
        }
        CHECK(collisions > 50);
        CHECK(e < 0.9 * e0);  // inelastic collisions dissipate
        CHECK((momentum() - p0).norm() < 1e-10 * scale);
    }
}

TEST_CASE("A square resting on a wall: two points, forces sum to the weight, equal shares", "[solver][polygon]") {
    const RegularPolygon<4> sq{std::sqrt(0.5)};  // unit square, side down at theta = pi/4
    const double h = 1e-3;
    auto make = [&] {
        System<RegularPolygon<4>> sys;
        sys.add_particle(sq, Pose{{0.3, 0.5}, std::numbers::pi / 4});
        sys.add_wall(HorizontalWall{0.0, 1.0, 0.0});
        sys.gravity = {0.0, -9.81};
        return sys;
    };
    SECTION("Coulomb wall: the two normal forces are determinate and equal") {
        auto sys = make();
        MoreauJean<RegularPolygon<4>, Coulomb, Coulomb> stepper(Coulomb(0.4), Coulomb(0.4), tight(h));
        for (int k = 0; k < 20; ++k) REQUIRE(stepper.step(sys).solve.converged);
        const auto& w = stepper.wall_contacts();
        REQUIRE(w.size() == 2);
        CHECK((w.rows[0].R[0] + w.rows[1].R[0]) / h == Approx(sys.mass[0] * 9.81).epsilon(1e-9));
        CHECK(w.rows[0].R[0] == Approx(w.rows[1].R[0]).epsilon(1e-9));
        CHECK(std::abs(sys.motion[0].vy) < 1e-12);
        CHECK(std::abs(sys.motion[0].w) < 1e-12);
        CHECK(sys.mass[0] == Approx(1.0));
    }
    SECTION("rough wall: the couples that lock rolling make the split indeterminate; the sum is the weight") {
        auto sys = make();
        MoreauJean<RegularPolygon<4>, Coulomb, RoughWall> stepper(Coulomb(0.4), RoughWall{}, tight(h));
        for (int k = 0; k < 20; ++k) REQUIRE(stepper.step(sys).solve.converged);
        const auto& w = stepper.wall_contacts();
        REQUIRE(w.size() == 2);
        CHECK((w.rows[0].R[0] + w.rows[1].R[0]) / h == Approx(sys.mass[0] * 9.81).epsilon(1e-9));
        CHECK(std::abs(sys.motion[0].w) < 1e-12);
    }
}

TEST_CASE("Two squares stacked face to face: a side-side pair carries the upper weight", "[solver][polygon]") {
    System<RegularPolygon<4>> sys;
    const RegularPolygon<4> sq{std::sqrt(0.5)};
    sys.add_particle(sq, Pose{{0.0, 0.5}, std::numbers::pi / 4});
    sys.add_particle(sq, Pose{{0.25, 1.5}, std::numbers::pi / 4});  // offset: a common segment of length 0.75
    sys.add_wall(HorizontalWall{0.0, 1.0, 0.0});
    sys.gravity = {0.0, -1.0};
    const double h = 1e-3;
    MoreauJean<RegularPolygon<4>, Coulomb, RoughWall> stepper(Coulomb(0.4), RoughWall{}, tight(h));
    for (int k = 0; k < 20; ++k) REQUIRE(stepper.step(sys).solve.converged);
    const auto& p = stepper.pair_contacts();
    REQUIRE(p.size() == 2);
    CHECK((p.rows[0].R[0] + p.rows[1].R[0]) / h == Approx(sys.mass[1]).epsilon(1e-9));
    // the resultant acts below the upper square's centre (x = 0.25): moment balance
    // contact abscissae from the lever cross products: r_j × n = r_x n_y when n = (0, n_y)
    REQUIRE(std::abs(p.rows[0].nx) < 1e-12);
    const double x0 = sys.pose[1].x.x() + p.rows[0].cross_n_j / p.rows[0].ny;
    const double x1 = sys.pose[1].x.x() + p.rows[1].cross_n_j / p.rows[1].ny;
    const double xr = (p.rows[0].R[0] * x0 + p.rows[1].R[0] * x1) / (p.rows[0].R[0] + p.rows[1].R[0]);
    CHECK(xr == Approx(0.25).margin(1e-9));
    CHECK(std::min(x0, x1) == Approx(-0.25).margin(1e-9));  // ends of the common segment [-0.25, 0.5]
    CHECK(std::max(x0, x1) == Approx(0.5).margin(1e-9));
}

TEST_CASE("A resting face keeps its two points from step to step (no flicker)", "[solver][polygon]") {
    for (double tilt : {0.0, 1e-6, 1e-3}) {
        System<RegularPolygon<6>> sys;
        const RegularPolygon<6> hex{0.5};
        const double side_down = -std::numbers::pi / 2 - std::numbers::pi / 6;  // side 0 faces −y
        sys.add_particle(hex, Pose{{0.0, hex.apothem()}, side_down});
        sys.add_particle(hex, Pose{{0.2, 3.0 * hex.apothem() + 1e-4}, side_down + tilt});
        sys.add_wall(HorizontalWall{0.0, 1.0, 0.0});
        sys.gravity = {0.0, -1.0};
        StepSettings st = tight(1e-3);
        st.alert = 0.02;
        MoreauJean<RegularPolygon<6>, Coulomb, RoughWall> stepper(Coulomb(0.4), RoughWall{}, st);
        INFO("tilt " << tilt);
        for (int k = 0; k < 300; ++k) {
            const auto rep = stepper.step(sys);
            REQUIRE(rep.pair_contacts == 2);
            REQUIRE(rep.side_side_pairs == 1);
        }
        const auto& p = stepper.pair_contacts();
        if (tilt < 1e-4)  // (the tilted one is still turning onto its face)
            CHECK((p.rows[0].R[0] + p.rows[1].R[0]) / 1e-3 == Approx(sys.mass[1]).epsilon(1e-6));
    }
}

TEST_CASE("Polygons meeting vertex to vertex and across the periodic boundary", "[solver][polygon][periodic]") {
    auto make = [](double shift) {
        System<RegularPolygon<4>> sys;
        sys.box = PeriodicBox{10.0};
        const RegularPolygon<4> sq{0.5};
        // corners pointing at each other (theta = 0 puts a vertex along +x)
        sys.add_particle(sq, Pose{{sys.box.wrap(9.6 + shift), 1.0}, 0.0}, 1.0, {0.5, 0.0}, 0.0);
        sys.add_particle(sq, Pose{{sys.box.wrap(0.45 + shift), 1.02}, std::numbers::pi / 4 * 0 + std::numbers::pi}, 1.0,
                         {-0.5, 0.0}, 0.0);
        return sys;
    };
    auto a = make(0.0), b = make(5.0);
    StepSettings st = tight(1e-3);
    st.alert = 0.01;
    MoreauJean<RegularPolygon<4>, Coulomb, RoughWall> sa(Coulomb(0.3), RoughWall{}, st), sb(Coulomb(0.3), RoughWall{}, st);
    std::size_t active = 0;
    for (int k = 0; k < 400; ++k) {
        const auto ra = sa.step(a), rb = sb.step(b);
        REQUIRE(ra.pair_contacts == rb.pair_contacts);
        active += ra.active_contacts;
        for (std::size_t i = 0; i < 2; ++i) {
            REQUIRE(std::isfinite(a.motion[i].vx));
            REQUIRE(std::isfinite(a.motion[i].w));
        }
    }
    CHECK(active > 0);
    for (std::size_t i = 0; i < 2; ++i) {
        CHECK(a.motion[i].vx == Approx(b.motion[i].vx).margin(1e-9));
        CHECK(a.motion[i].vy == Approx(b.motion[i].vy).margin(1e-9));
        CHECK(a.motion[i].w == Approx(b.motion[i].w).margin(1e-9));
    }
    // momentum kept through the corner impact
    CHECK(a.mass[0] * a.motion[0].vx + a.mass[1] * a.motion[1].vx == Approx(0.0).margin(1e-12));
}


TEST_CASE("Relaxed local update: R_old + omega (R_GS - R_old) projected on the cone, norms of the exact step",
          "[solver][relaxation]") {
    // one contact between bodies 0 and 1, normal +y, W = diag(1, 1), at the local
    // velocity U = (-2, 0.5) with the impulse R_old = (1, 0)
    RowOf<Coulomb> r;
    r.i = 0;
    r.j = 1;
    r.law.mu = 0.4;
    r.W = {1.0, 0.0, 0.0, 1.0};
    r.bias = -2.0;
    BodyMotion a, b;
    a.vx = -0.5;  // u_t = n_x dv_y - n_y dv_x = 0.5
    const std::array<double, 2> old{1.0, 0.0};
    auto update = [&](double omega) {
        RowOf<Coulomb> row = r;
        row.R = old;
        detail::NormSums sums;
        const auto relaxed = detail::Relaxation{omega};
        const auto dR = omega == 1.0 ? detail::local_update<Coulomb>(row, a, b, sums, detail::NoRelaxation{})
                                     : detail::local_update<Coulomb>(row, a, b, sums, relaxed);
        CHECK(dR[0] == Approx(row.R[0] - old[0]));
        CHECK(dR[1] == Approx(row.R[1] - old[1]));
        return std::make_pair(row.R, sums);
    };
    // b = U - W R_old = (-3, 0.5): U = b + W R = 0 at R_GS = (3, -0.5), inside the cone (0.5 <= 0.4 * 3)
    const auto [exact, exact_sums] = update(1.0);
    REQUIRE(exact[0] == Approx(3.0));
    REQUIRE(exact[1] == Approx(-0.5));
    const auto [half, half_sums] = update(0.5);
    CHECK(half[0] == Approx(2.0));   // 1 + 0.5 (3 - 1)
    CHECK(half[1] == Approx(-0.25));
    CHECK(half_sums.dU2 == Approx(exact_sums.dU2));  // the norms read the exact step, not the relaxed one
    CHECK(half_sums.WR2 == Approx(exact_sums.WR2));
    const auto [over, over_sums] = update(1.9);
    // R_old + 1.9 (R_GS - R_old) = (4.8, -0.95) lies inside the cone (0.95 <= 1.92): no change by the projection
    CHECK(over[0] == Approx(4.8));
    CHECK(over[1] == Approx(-0.95));
    // from outside the cone, R_old = (1, 3): R_GS = (3, 1.2) slides, and R_old + 0.5 (R_GS - R_old)
    // = (2, 2.1) would lie outside it too (2.1 > 0.8): the projection brings it back
    RowOf<Coulomb> outside = r;
    outside.R = {1.0, 3.0};
    detail::NormSums sums;
    (void)detail::local_update<Coulomb>(outside, a, b, sums, detail::Relaxation{0.5});
    CHECK(std::abs(outside.R[1]) <= 0.4 * outside.R[0] + 1e-15);
    StepSettings bad;
    bad.nlgs.relaxation = 2.0;
    CHECK_THROWS_WITH(bad.validate(), Catch::Contains("relaxation must lie in (0, 2)"));
    bad.nlgs.relaxation = 0.0;
    CHECK_THROWS_WITH(bad.validate(), Catch::Contains("relaxation"));
}

TEST_CASE("The swept alert finds the contacts that close within a step", "[solver][alert]") {
    // Two disks approaching at 2 with a gap of 0.25 and h = 0.1: at the predicted
    // configuration (θ = 0.5) the gap is 0.15, beyond the fixed alert 0.05, and the
    // step closes it to 0.05; the next step finds them overlapping by 0.05. With
    // k = 1 the pair's alert is 0.05 + 0.1 × 2 = 0.25: the contact is in the first
    // step's problem, u_n ≥ −g/h = −1.5, and the perfectly inelastic impact ends
    // with the gap open and the momentum kept.
    auto disks = [] {
        System<Disk> sys;
        sys.box = PeriodicBox{20.0};
        sys.add_particle(Disk{0.5}, Pose{{5.0, 1.0}, 0.0}, 1.0, {1.0, 0.0});
        sys.add_particle(Disk{0.5}, Pose{{6.25, 1.0}, 0.0}, 1.0, {-1.0, 0.0});
        return sys;
    };
    auto smallest_gap = [&disks](double k) {
        auto sys = disks();
        StepSettings st = tight(0.1);
        st.alert_sweep = k;
        MoreauJean<Disk, Coulomb, RoughWall> stepper(Coulomb(0.4), RoughWall{}, st);
        double gap = 1.0;
        for (int s = 0; s < 6; ++s) {
            stepper.step(sys);
            gap = std::min(gap, (sys.pose[1].x - sys.pose[0].x).norm() - 1.0);
            REQUIRE(sys.motion[0].vx + sys.motion[1].vx == Approx(0.0).margin(1e-12));
        }
        return gap;
    };
    CHECK(smallest_gap(0.0) == Approx(-0.05).margin(1e-9));  // the fixed alert: an overlap of 0.05
    CHECK(smallest_gap(1.0) > -1e-12);                        // swept: none
    CHECK(smallest_gap(1.0) < 0.1);                           // and they did meet

    // A square spinning at 10 rad/s just above a floor (gap 0.108 under its
    // lower side, its corners at R = 0.5): near the floor a corner descends
    // about 0.02 a step, four times the fixed alert, so the fixed alert finds
    // it already in the floor (by 0.0106 from this start; 0 to 0.015 as the
    // start varies); the swept one (ω R enters the bound) keeps it out, within
    // the step's second-order term R (ω h)² / 2 = 2.5e-3.
    auto deepest_corner = [](double k) {
        System<RegularPolygon<4>> sys;
        sys.box = PeriodicBox{20.0};
        const double R = 0.5, half_side = R / std::sqrt(2.0);
        sys.add_particle(RegularPolygon<4>{R}, Pose{{5.0, half_side + 0.108}, std::numbers::pi / 4}, 1.0, {0.0, 0.0}, 10.0);
        sys.add_wall(HorizontalWall{0.0, 1.0, 0.0});
        StepSettings st = tight(0.01);
        st.alert = 0.005;
        st.alert_sweep = k;
        MoreauJean<RegularPolygon<4>, Coulomb, RoughWall> stepper(Coulomb(0.4), RoughWall{}, st);
        double depth = 0.0;
        std::size_t touching = 0;
        for (int s = 0; s < 100; ++s) {
            touching += stepper.step(sys).active_contacts;
            for (int v = 0; v < 4; ++v)
                depth = std::max(depth, -(sys.pose[0].x.y() + R * std::sin(sys.pose[0].theta + v * std::numbers::pi / 2)));
        }
        return std::pair{depth, touching};
    };
    const auto [fixed, fixed_touching] = deepest_corner(0.0);
    const auto [swept, swept_touching] = deepest_corner(1.0);
    INFO("deepest corner: fixed alert " << fixed << ", swept " << swept);
    CHECK(fixed > 0.005);         // the corner passed through the floor between two detections,
    CHECK(fixed_touching == 0u);  // unresisted: it was rising again when found
    CHECK(swept < 2.5e-3);
    CHECK(swept_touching > 0u);  // the floor stopped it
}

TEST_CASE("Redetection adds the contacts that the solved velocities close", "[solver][alert]") {
    // Disk A at 2 touches B at rest, B is 0.03 from C at rest (alert 0.02, h = 0.1,
    // θ = 0.5). B and C start at rest, so their swept alert is the fixed one and
    // B–C is not in the problem; the impact sends B on at 1, which closes their
    // gap by θ h × 1 = 0.05: an overlap of 0.02. Detected again at B's solved
    // velocity, B–C (alert 0.02 + 0.1 × 1) joins and the step is solved again:
    // A and B at (2 − 0.3)/3 + 0.3 = 0.7667, C at 0.4667, B–C closing at
    // g/h = 0.3 and left 0.015 apart.
    auto run = [](int redetect, double k = 1.0, double gap = 0.03) {
        System<Disk> sys;
        sys.box = PeriodicBox{20.0};
        sys.add_particle(Disk{0.5}, Pose{{5.0, 1.0}, 0.0}, 1.0, {2.0, 0.0});
        sys.add_particle(Disk{0.5}, Pose{{6.0, 1.0}, 0.0});
        sys.add_particle(Disk{0.5}, Pose{{7.0 + gap, 1.0}, 0.0});
        StepSettings st = tight(0.1);
        st.alert = 0.02;
        st.alert_sweep = k;
        st.redetect = redetect;
        MoreauJean<Disk, Coulomb, RoughWall> stepper(Coulomb(0.4), RoughWall{}, st);
        const StepReport rep = stepper.step(sys);
        return std::tuple{(sys.pose[2].x - sys.pose[1].x).norm() - 1.0, sys, rep};
    };
    const auto [gap0, sys0, rep0] = run(0);
    CHECK(gap0 == Approx(-0.02).margin(1e-9));
    CHECK(rep0.redetections == 0);
    const auto [gap1, sys1, rep1] = run(1);
    CHECK(rep1.redetections == 1);
    CHECK(gap1 == Approx(0.015).margin(1e-9));
    CHECK(sys1.motion[0].vx == Approx(2.3 / 3.0).margin(1e-9));
    CHECK(sys1.motion[1].vx == Approx(2.3 / 3.0).margin(1e-9));
    CHECK(sys1.motion[2].vx == Approx(1.4 / 3.0).margin(1e-9));
    CHECK(rep1.pair_contacts == 2u);

    // k = 0.5 and a gap of 0.045: the first pass finds B–C (alert 0.02 + 0.05 × 1);
    // the second solve closes it at g/h = 0.45 only, whose alert (0.0425) is below
    // the gap: the second pass keeps what the first found, adds nothing, and the
    // step ends at the closed form (A, B at 2.45/3, C at 1.1/3, 0.0225 apart).
    const auto [gap2, sys2, rep2] = run(2, 0.5, 0.045);
    CHECK(rep2.redetections == 1);
    CHECK(gap2 == Approx(0.0225).margin(1e-9));
    CHECK(sys2.motion[2].vx == Approx(1.1 / 3.0).margin(1e-9));

    StepSettings bad = tight(0.1);
    bad.redetect = 1;  // without a swept alert there is nothing to redetect with
    CHECK_THROWS_WITH(bad.validate(), Catch::Contains("redetect needs a swept alert"));
}
