// The exact local solvers against an independent brute-force enumeration:
// every case of the law is posed as one 2D×2D linear system in (R, U) and
// solved with Eigen's full-pivot LU; its admissibility is checked here, apart
// from gouge's own case code.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <random>

#include "gouge/law/coulomb.hpp"
#include "gouge/law/rolling_friction.hpp"
#include "gouge/law/rough_wall.hpp"

using namespace gouge;

namespace {

template <int D>
struct Candidate {
    Eigen::Matrix<double, D, 1> R, U;
};

// Tangential/rolling state of a brute-force case: 0 stick, +1 slide/roll with u > 0, −1 with u < 0.
template <int D>
bool brute_case(const LocalProblem<D>& p, bool open, int st, int sr, Candidate<D>& out) {
    Eigen::Matrix<double, 2 * D, 2 * D> A = Eigen::Matrix<double, 2 * D, 2 * D>::Zero();
    Eigen::Matrix<double, 2 * D, 1> y = Eigen::Matrix<double, 2 * D, 1>::Zero();
    // U − W R = b
    for (int r = 0; r < D; ++r) {
        A(r, D + r) = 1.0;
        for (int c = 0; c < D; ++c) A(r, c) = -p.W[r * D + c];
        y(r) = p.b[r];
    }
    if (open) {
        for (int r = 0; r < D; ++r) A(D + r, r) = 1.0;  // R = 0
    } else {
        A(D, D) = 1.0;  // U_n = 0
        const int states[2] = {st, sr};
        const double bound[2] = {p.mu, p.roll_limit};
        for (int a = 1; a < D; ++a) {
            if (states[a - 1] == 0) {
                A(D + a, D + a) = 1.0;  // U_a = 0
            } else {                     // R_a = −s bound R_n
                A(D + a, a) = 1.0;
                A(D + a, 0) = states[a - 1] * bound[a - 1];
            }
        }
    }
    Eigen::FullPivLU<Eigen::Matrix<double, 2 * D, 2 * D>> lu(A);
    if (!lu.isInvertible()) return false;
    const Eigen::Matrix<double, 2 * D, 1> x = lu.solve(y);
    out.R = x.template head<D>();
    out.U = x.template tail<D>();
    return true;
}

struct Scales {
    double u, r;
};

template <int D>
Scales scales_of(const LocalProblem<D>& p, const Eigen::Matrix<double, D, 1>& R) {
    double u = 0.0;
    for (double x : p.b) u = std::max(u, std::abs(x));
    return {u, std::max(R.cwiseAbs().maxCoeff(), u / p.W[0])};
}

// Every condition of the law, to `tol` relative to the scales.
template <int D>
bool satisfies_law(const LocalProblem<D>& p, const Eigen::Matrix<double, D, 1>& R,
                   const Eigen::Matrix<double, D, 1>& U, double tol) {
    const Scales s = scales_of(p, R);
    const double eu = tol * s.u, er = tol * s.r;
    if (R(0) < -er || U(0) < -eu) return false;
    if (R(0) > er && U(0) > eu) return false;  // complementarity
    const double bound[2] = {p.mu, p.roll_limit};
    for (int a = 1; a < D; ++a) {
        const double lim = bound[a - 1] * R(0);
        if (std::abs(R(a)) > lim + er) return false;        // inside the cone
        if (std::abs(R(a)) < lim - er && std::abs(U(a)) > eu) return false;  // strictly inside: no slip
        if (U(a) > eu && std::abs(R(a) + lim) > er) return false;  // slipping +: impulse −bound
        if (U(a) < -eu && std::abs(R(a) - lim) > er) return false;
    }
    return true;
}

// skew > 0 adds skew (A − Aᵀ) with A's entries in [−1, 1]: a block that is not
// symmetric, as the stand-alone problems of solver/fc2d_solvers.hpp have.
template <int D>
LocalProblem<D> random_problem(std::mt19937_64& rng, bool from_geometry, double skew = 0.0) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.05, 2.0);
    LocalProblem<D> p;
    Eigen::Matrix<double, D, D> W;
    if (from_geometry) {  // a real contact: two bodies, random masses, normals and levers
        const double ang = 3.2 * u(rng);
        const Eigen::Vector2d n(std::cos(ang), std::sin(ang)), t(-n.y(), n.x());
        Eigen::Matrix<double, D, 3> Gi, Gj;
        const Eigen::Vector2d ri(u(rng), u(rng)), rj(u(rng), u(rng));
        auto cr = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
        Gi.row(0) << n.x(), n.y(), cr(ri, n);
        Gi.row(1) << t.x(), t.y(), cr(ri, t);
        Gj.row(0) << n.x(), n.y(), cr(rj, n);
        Gj.row(1) << t.x(), t.y(), cr(rj, t);
        if constexpr (D == 3) {
            Gi.row(2) << 0, 0, 1;
            Gj.row(2) << 0, 0, 1;
        }
        const double mi = pos(rng), mj = pos(rng);
        const Eigen::Vector3d Mi(1 / mi, 1 / mi, 1 / (mi * pos(rng))), Mj(1 / mj, 1 / mj, 1 / (mj * pos(rng)));
        W = Gi * Mi.asDiagonal() * Gi.transpose() + Gj * Mj.asDiagonal() * Gj.transpose();
    } else {
        Eigen::Matrix<double, D, D> A;
        for (int r = 0; r < D; ++r)
            for (int c = 0; c < D; ++c) A(r, c) = u(rng);
        W = A * A.transpose() + 0.05 * Eigen::Matrix<double, D, D>::Identity();
    }
    for (int r = 0; r < D; ++r)
        for (int c = 0; c < D; ++c) p.W[r * D + c] = 0.5 * (W(r, c) + W(c, r));
    if (skew > 0.0) {
        for (int r = 0; r < D; ++r)
            for (int c = r + 1; c < D; ++c) {
                const double a = skew * u(rng);
                p.W[r * D + c] += a;
                p.W[c * D + r] -= a;
            }
    }
    for (int r = 0; r < D; ++r) p.b[r] = u(rng);
    p.mu = 1.5 * std::abs(u(rng));
    p.roll_limit = std::abs(u(rng));
    return p;
}

// All admissible brute-force solutions, in the law's order of cases.
template <int D, std::size_t N>
std::vector<Candidate<D>> admissible(const LocalProblem<D>& p, const std::array<LocalCase, N>& cases) {
    std::vector<Candidate<D>> out;
    auto sign = [](Mode m) { return m == Mode::stick ? 0 : (m == Mode::positive ? 1 : -1); };
    for (const auto& c : cases) {
        Candidate<D> k;
        if (!brute_case(p, c.open, sign(c.tangential), sign(c.rolling), k)) continue;
        if (satisfies_law<D>(p, k.R, k.U, 1e-11)) out.push_back(k);
    }
    return out;
}

template <class Law>
void check_law(int trials, std::uint64_t seed, double skew = 0.0) {
    constexpr int D = Law::dofs;
    std::mt19937_64 rng(seed);
    int unique = 0, several = 0, none = 0;
    for (int k = 0; k < trials; ++k) {
        const auto p = random_problem<D>(rng, k % 2 == 0, skew);
        const auto Rg = Law::solve(p);
        const auto Ug = local_velocity(p, Rg);
        const Eigen::Matrix<double, D, 1> R = Eigen::Map<const Eigen::Matrix<double, D, 1>>(Rg.data());
        const Eigen::Matrix<double, D, 1> U = Eigen::Map<const Eigen::Matrix<double, D, 1>>(Ug.data());
        INFO("trial " << k);
        REQUIRE(satisfies_law<D>(p, R, U, 1e-12));
        const auto sols = admissible(p, Law::cases);
        if (sols.empty()) {
            ++none;
            continue;
        }
        (sols.size() == 1 ? unique : several)++;
        const Scales s = scales_of(p, R);
        bool matches_one = false;
        for (const auto& c : sols) matches_one |= (c.R - R).cwiseAbs().maxCoeff() <= 1e-9 * s.r;
        REQUIRE(matches_one);
        if (sols.size() == 1) REQUIRE((sols[0].R - R).cwiseAbs().maxCoeff() <= 1e-9 * s.r);
    }
    // the brute force must find the solution gouge found in (nearly) every trial
    CHECK(none == 0);
    CHECK(unique > trials / 2);
    WARN("unique " << unique << ", several " << several << ", none " << none);
}

}  // namespace

TEST_CASE("Coulomb local solve is exact and equals the brute-force enumeration", "[law]") {
    check_law<Coulomb>(5000, 11);
}

TEST_CASE("Coulomb local solve of a non-symmetric block equals the brute-force enumeration", "[law]") {
    // W_nt ≠ W_tn, as in Siconos's slider-crank problems (solved by solver/fc2d_solvers.hpp)
    check_law<Coulomb>(5000, 21, 0.5);
}

TEST_CASE("Rolling friction local solve is exact and equals the brute-force enumeration", "[law]") {
    check_law<RollingFriction>(5000, 12);
}

TEST_CASE("case_admissible is case_violation <= tolerance without the divisions", "[law]") {
    // every closed case's own solution (admissible or not), and points moved
    // across each bound, in R and in U, to a few tolerances of its scale: the
    // two tests must agree on all, also on those near the threshold
    std::mt19937_64 rng(31);
    int agree_true = 0, agree_false = 0, near_threshold = 0;
    auto both = [&](const LocalProblem<3>& p, const LocalVector<3>& R, const LocalVector<3>& U, const LocalCase& c) {
        const double v = case_violation(p, R, U, c, LocalScales<3>(p));
        const bool by_violation = v <= local_case_tolerance;
        INFO("case_violation / tolerance = " << v / local_case_tolerance << ", R = (" << R[0] << ", " << R[1] << ", "
             << R[2] << "), U = (" << U[0] << ", " << U[1] << ", " << U[2] << ")");
        REQUIRE(case_admissible(p, R, U, c) == by_violation);
        (by_violation ? agree_true : agree_false)++;
        near_threshold += v >= 0.3 * local_case_tolerance && v <= 3.0 * local_case_tolerance;
    };
    for (int k = 0; k < 4000; ++k) {
        const auto p = random_problem<3>(rng, k % 2 == 0);
        const LocalScales<3> s(p);
        for (std::size_t ci = 1; ci < RollingFriction::cases.size(); ++ci) {
            const LocalCase c = RollingFriction::cases[ci];
            LocalVector<3> R;
            if (!RollingFriction::solve_case(p, c.tangential, c.rolling, R)) continue;
            const LocalVector<3> U = local_velocity(p, R);
            both(p, R, U, c);
            for (double f : {0.3, 1.7}) {  // not summing to 1 when two terms are moved: no tie for rounding to break
                // impulses past their bounds (stick modes): r_t, m at ±bound + f tolerances of r_i
                const double ri = std::max(s.impulse, std::abs(R[0]));
                auto Q = R;
                Q[1] = std::copysign(p.mu * R[0] + f * local_case_tolerance * ri, R[1]);
                both(p, Q, U, c);
                Q = R;
                Q[2] = std::copysign(p.roll_limit * R[0] + f * local_case_tolerance * ri, R[2]);
                both(p, Q, U, c);
                Q = R;  // r_n below zero by f tolerances of r_i
                Q[0] = -f * local_case_tolerance * ri;
                Q[1] = Q[2] = 0.0;
                both(p, Q, U, c);
                // velocities of the wrong sign (sliding and rolling modes) by f tolerances of V
                auto W = U;
                W[1] = (c.tangential == Mode::positive ? -1.0 : 1.0) * f * local_case_tolerance * s.velocity;
                W[2] = (c.rolling == Mode::positive ? -1.0 : 1.0) * f * local_case_tolerance * s.velocity;
                both(p, R, W, c);
            }
        }
    }
    CHECK(agree_true > 1000);
    CHECK(agree_false > 1000);
    CHECK(near_threshold > 1000);  // the threshold itself is exercised, not only points far from it
}

TEST_CASE("Coulomb local solve: closed forms of simple cases", "[law]") {
    LocalProblem<2> p;
    p.W = {2.0, 0.0, 0.0, 4.0};
    p.mu = 0.5;
    p.b = {-1.0, 0.1};  // stick: r = −W⁻¹ b = (0.5, −0.025), |r_t| < μ r_n
    auto R = Coulomb::solve(p);
    CHECK(R[0] == Approx(0.5));
    CHECK(R[1] == Approx(-0.025));
    p.b = {-1.0, 2.0};  // slide+: r_n = 0.5, r_t = −0.25, u_t = 2 − 1 = 1 > 0
    R = Coulomb::solve(p);
    CHECK(R[0] == Approx(0.5));
    CHECK(R[1] == Approx(-0.25));
    p.b = {0.3, 2.0};  // open
    R = Coulomb::solve(p);
    CHECK(R[0] == 0.0);
    CHECK(R[1] == 0.0);
}

TEST_CASE("Rough wall: open or stuck, exactly one case when the normal row decouples", "[law]") {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.1, 2.0);
    for (int k = 0; k < 2000; ++k) {
        LocalProblem<3> p;
        // disk on a flat wall: W_nt = W_nw = 0, (t, w) block SPD
        const double im = pos(rng), inv_inertia = pos(rng), R = pos(rng);
        p.W = {im, 0, 0, 0, im + R * R * inv_inertia, -R * inv_inertia, 0, -R * inv_inertia, inv_inertia};
        p.b = {u(rng), u(rng), u(rng)};
        const auto Rg = RoughWall::solve(p);
        const auto Ug = local_velocity(p, Rg);
        if (p.b[0] >= 0.0) {
            CHECK(Rg == LocalVector<3>{0.0, 0.0, 0.0});
        } else {
            CHECK(Rg[0] > 0.0);
            CHECK(std::abs(Ug[0]) < 1e-12);
            CHECK(std::abs(Ug[1]) < 1e-12);
            CHECK(std::abs(Ug[2]) < 1e-12);
            CHECK(RoughWall::natural_map_residual(p, Rg, 1.0 / p.W[0]) < 1e-24);
        }
    }
}

TEST_CASE("Natural-map residual vanishes at the exact solution and not elsewhere", "[law]") {
    std::mt19937_64 rng(7);
    for (int k = 0; k < 1000; ++k) {
        const auto p2 = random_problem<2>(rng, true);
        const auto R2 = Coulomb::solve(p2);
        const double scale2 = std::max(1.0, R2[0] * R2[0]);
        CHECK(Coulomb::natural_map_residual(p2, R2, 1.0 / p2.W[0]) < 1e-20 * scale2);
        auto off = R2;
        off[0] += 0.1;
        CHECK(Coulomb::natural_map_residual(p2, off, 1.0 / p2.W[0]) > 1e-6);
        const auto p3 = random_problem<3>(rng, true);
        const auto R3 = RollingFriction::solve(p3);
        CHECK(RollingFriction::natural_map_residual(p3, R3, 1.0 / p3.W[0]) < 1e-20 * std::max(1.0, R3[0] * R3[0]));
    }
}

TEST_CASE("Cone projections are projections", "[law]") {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int k = 0; k < 2000; ++k) {
        const double mu = std::abs(u(rng)), L = std::abs(u(rng));
        const std::array<double, 3> y{u(rng), u(rng), u(rng)};
        const auto q = project_on_rolling_cone(y, mu, L);
        // in the cone
        CHECK(q[0] >= 0.0);
        CHECK(std::abs(q[1]) <= mu * q[0] + 1e-12);
        CHECK(std::abs(q[2]) <= L * q[0] + 1e-12);
        // idempotent, and no sampled cone point is nearer
        const auto qq = project_on_rolling_cone(q, mu, L);
        for (int a = 0; a < 3; ++a) CHECK(qq[a] == Approx(q[a]).margin(1e-12));
        auto dist = [&](const std::array<double, 3>& z) {
            return std::hypot(z[0] - y[0], z[1] - y[1], z[2] - y[2]);
        };
        for (int s = 0; s < 20; ++s) {
            const double rn = std::abs(u(rng));
            const std::array<double, 3> z{rn, mu * rn * std::clamp(u(rng), -1.0, 1.0), L * rn * std::clamp(u(rng), -1.0, 1.0)};
            CHECK(dist(q) <= dist(z) + 1e-12);
        }
        const std::array<double, 2> y2{y[0], y[1]};
        const auto q2 = project_on_friction_cone(y2, mu);
        const auto q3 = project_on_rolling_cone({y[0], y[1], 0.0}, mu, 0.0);
        CHECK(q2[0] == Approx(q3[0]).margin(1e-12));
        CHECK(q2[1] == Approx(q3[1]).margin(1e-12));
    }
}

