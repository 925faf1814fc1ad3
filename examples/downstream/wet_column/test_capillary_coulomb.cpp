// Tests of the downstream law (capillary_coulomb.hpp), built against the
// installed gouge package:
// - its exact local solve equals an independent enumeration of the law's
//   cases, posed in (R, U) without the change of unknowns the solve uses;
// - through gouge's unchanged stepper, closed forms: a disk pulled off a floor
//   holds iff m g ≤ f_c; a disk at a gap below δ is pulled at f_c / m.
#define CATCH_CONFIG_MAIN
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include <gouge/gouge.hpp>

#include "capillary_coulomb.hpp"

using gouge::LocalProblem;
using gouge::LocalVector;
using wet::CapillaryCoulomb;

namespace {

// A contact between two bodies of random masses, normal and levers: W = G M⁻¹ Gᵀ (symmetric positive
// definite), b random, μ random.
LocalProblem<2> random_contact(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.05, 2.0);
    const double ang = 3.2 * u(rng);
    const Eigen::Vector2d n(std::cos(ang), std::sin(ang)), t(-n.y(), n.x());
    const Eigen::Vector2d ri(u(rng), u(rng)), rj(u(rng), u(rng));
    auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
    Eigen::Matrix<double, 2, 3> Gi, Gj;
    Gi << n.x(), n.y(), cross(ri, n), t.x(), t.y(), cross(ri, t);
    Gj << n.x(), n.y(), cross(rj, n), t.x(), t.y(), cross(rj, t);
    const Eigen::Vector3d Mi(1 / pos(rng), 1 / pos(rng), 1 / pos(rng)), Mj(1 / pos(rng), 1 / pos(rng), 1 / pos(rng));
    const Eigen::Matrix2d W = Gi * Mi.asDiagonal() * Gi.transpose() + Gj * Mj.asDiagonal() * Gj.transpose();
    LocalProblem<2> p;
    for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) p.W[r * 2 + c] = W(r, c);
    p.b = {u(rng), u(rng)};
    p.mu = 0.8 * pos(rng);
    return p;
}

// The law's cases posed directly in (R, U): U − W R = b and
//   open:   R_n = −c, R_t = 0;
//   closed: U_n = 0 and U_t = 0 (stick) or R_t = ∓μ (R_n + c) (slide ±).
// Returns the R of every admissible case (signs and bounds hold).
std::vector<Eigen::Vector2d> enumerate_cases(const LocalProblem<2>& p, double mu, double c) {
    std::vector<Eigen::Vector2d> out;
    for (int kase = 0; kase < 4; ++kase) {  // open, stick, slide+, slide−
        Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
        Eigen::Vector4d y = Eigen::Vector4d::Zero();
        for (int r = 0; r < 2; ++r) {
            A(r, 2 + r) = 1.0;
            for (int q = 0; q < 2; ++q) A(r, q) = -p.W[r * 2 + q];
            y(r) = p.b[r];
        }
        if (kase == 0) {
            A(2, 0) = 1.0, y(2) = -c;
            A(3, 1) = 1.0;
        } else {
            A(2, 2) = 1.0;
            if (kase == 1) {
                A(3, 3) = 1.0;
            } else {
                const double s = kase == 2 ? 1.0 : -1.0;
                A(3, 1) = 1.0, A(3, 0) = s * mu, y(3) = -s * mu * c;
            }
        }
        Eigen::FullPivLU<Eigen::Matrix4d> lu(A);
        if (!lu.isInvertible()) continue;
        const Eigen::Vector4d x = lu.solve(y);
        const double scale = std::max({std::abs(p.b[0]), std::abs(p.b[1]), c * p.W[0], 1e-300});
        const double eu = 1e-11 * scale, er = 1e-11 * scale / p.W[0];
        const double Rn = x(0), Rt = x(1), Un = x(2), Ut = x(3);
        bool ok = false;
        if (kase == 0) ok = Un >= -eu;
        if (kase == 1) ok = Rn + c >= -er && std::abs(Rt) <= mu * (Rn + c) + er;
        if (kase == 2) ok = Rn + c >= -er && Ut >= -eu;
        if (kase == 3) ok = Rn + c >= -er && Ut <= eu;
        if (ok) out.push_back(x.head<2>());
    }
    return out;
}

gouge::StepSettings tight(double dt) {
    gouge::StepSettings s;
    s.dt = dt;
    s.alert = 0.05;
    s.overlap_correction = 0.0;  // the closed forms are for the gap term max(g, 0)/h
    s.nlgs.tolerance = 1e-13;
    s.nlgs.max_iterations = 200000;
    return s;
}

gouge::System<gouge::Disk> disk_above_floor(double gap, gouge::Vec2 gravity) {
    gouge::System<gouge::Disk> sys;
    sys.add_particle(gouge::Disk{0.5}, gouge::Pose{{0.0, 0.5 + gap}, 0.0});
    sys.add_wall(gouge::HorizontalWall{0.0, 1.0, 0.0});
    sys.gravity = gravity;
    return sys;
}

using Stepper = gouge::MoreauJean<gouge::Disk, gouge::Coulomb, CapillaryCoulomb>;

}  // namespace

TEST_CASE("The local solve equals an independent enumeration of the law's cases", "[law]") {
    std::mt19937_64 rng(41);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int open = 0, stick = 0, slide = 0;
    for (int trial = 0; trial < 4000; ++trial) {
        const LocalProblem<2> p = random_contact(rng);
        const CapillaryCoulomb::Parameters k{p.mu, trial % 7 == 0 ? 0.0 : 2.0 * u(rng) / p.W[0]};
        const LocalVector<2> R = CapillaryCoulomb::solve(p, k);
        const auto cases = enumerate_cases(p, k.mu, k.cohesion);
        INFO("trial " << trial << ": mu " << k.mu << ", c " << k.cohesion << ", b (" << p.b[0] << ", " << p.b[1] << ")");
        REQUIRE_FALSE(cases.empty());  // W is positive definite: the law has a solution
        double nearest = INFINITY;
        for (const auto& c : cases) nearest = std::min(nearest, std::hypot(R[0] - c(0), R[1] - c(1)));
        const double scale = std::max({std::abs(p.b[0]), std::abs(p.b[1]), k.cohesion * p.W[0]}) / p.W[0];
        CHECK(nearest <= 1e-9 * scale);
        CHECK(CapillaryCoulomb::natural_map_residual(p, k, R, 1.0 / p.W[0]) <= 1e-18 * scale * scale);
        const double lift = R[0] + k.cohesion;
        if (lift <= 1e-12 * scale)
            ++open;
        else if (std::abs(std::abs(R[1]) - k.mu * lift) > 1e-9 * scale)
            ++stick;
        else
            ++slide;
        if (k.cohesion == 0.0) {  // no bridge: gouge's Coulomb solution, bit for bit
            const LocalVector<2> C = gouge::Coulomb::solve(p, gouge::Coulomb::Parameters{k.mu});
            CHECK(R[0] == C[0]);
            CHECK(R[1] == C[1]);
        }
    }
    INFO("open " << open << ", stick " << stick << ", slide " << slide);
    CHECK(open > 200);  // every case occurs often
    CHECK(stick > 200);
    CHECK(slide > 200);
}

TEST_CASE("A bridge forms up to the rupture distance", "[law]") {
    const CapillaryCoulomb law(0.3, 2.0, 0.05);
    CHECK(law.parameters(gouge::ContactGeometry{-1e-3, 0.0}, 0.1).cohesion == Approx(0.2));
    CHECK(law.parameters(gouge::ContactGeometry{0.04, 0.0}, 0.1).cohesion == Approx(0.2));
    CHECK(law.parameters(gouge::ContactGeometry{0.06, 0.0}, 0.1).cohesion == 0.0);
    CHECK(law.parameters(gouge::ContactGeometry{0.06, 0.0}, 0.1).mu == 0.3);
    CHECK_THROWS_WITH(CapillaryCoulomb(0.3, -1.0), Catch::Contains("cohesion force must be >= 0"));
    CHECK_THROWS_WITH(CapillaryCoulomb(0.3, 1.0, -0.1), Catch::Contains("rupture distance must be >= 0"));
}

TEST_CASE("Through gouge's stepper: a disk pulled off a floor holds iff m g <= f_c", "[solver][closed-form]") {
    const double g = 9.81, h = 1e-3;
    for (double ratio : {0.5, 0.95, 1.05, 2.0}) {
        auto sys = disk_above_floor(0.0, {0.0, g});  // gravity pulls the disk away from the floor it touches
        const double m = sys.mass[0], fc = m * g / ratio;
        Stepper stepper(gouge::Coulomb(0.4), CapillaryCoulomb(0.4, fc), tight(h));
        INFO("m g / f_c = " << ratio);
        stepper.step(sys);
        if (ratio <= 1.0) {  // held: at rest, the floor pulling with m g
            for (int k = 0; k < 99; ++k) stepper.step(sys);
            CHECK(std::abs(sys.motion[0].vy) < 1e-12);
            CHECK(sys.pose[0].x.y() == Approx(0.5).epsilon(1e-12));
            REQUIRE(stepper.wall_contacts().size() == 1);
            CHECK(stepper.wall_contacts().rows[0].R[0] / h == Approx(-m * g).epsilon(1e-9));
        } else {  // torn off in the first step by m g − f_c, then free (δ = 0: no bridge at a distance)
            CHECK(sys.motion[0].vy == Approx(h * (g - fc / m)).epsilon(1e-9));
            const double v1 = sys.motion[0].vy;
            for (int k = 0; k < 10; ++k) stepper.step(sys);
            CHECK(sys.motion[0].vy == Approx(v1 + 10 * h * g).epsilon(1e-9));
        }
    }
}

TEST_CASE("Through gouge's stepper: a bridge across a gap below delta pulls at f_c / m", "[solver][closed-form]") {
    const double h = 1e-3, gap = 0.01, fc = 3.0;
    for (double delta : {0.0, 0.02}) {
        auto sys = disk_above_floor(gap, {0.0, 0.0});
        const double m = sys.mass[0];
        Stepper stepper(gouge::Coulomb(0.4), CapillaryCoulomb(0.4, fc, delta), tight(h));
        stepper.step(sys);
        INFO("delta = " << delta);
        // the gap stays open in one step (h f_c / m · h ≪ gap): the open case, R_n = −f_c h or 0
        CHECK(sys.motion[0].vy == Approx(delta > gap ? -h * fc / m : 0.0).margin(1e-15));
    }
}
