// Anisotropies (both estimators), force PDF exponents, the 2-core against an
// independent peeling, and the picture and VTK writers.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>
#include <regex>

#include "gouge/analysis/anisotropy.hpp"
#include "gouge/analysis/coordination.hpp"
#include "gouge/analysis/force_pdf.hpp"
#include "gouge/io/svg_network.hpp"
#include "gouge/law/coulomb.hpp"
#include "gouge/law/rough_wall.hpp"
#include "support/hand_contacts.hpp"

using namespace gouge;

namespace {

// Contacts whose orientations follow P(θ) = (1/π)[1 + a_c cos 2(θ − θ₀)], whose
// normal forces have the mean f₀[1 + a_n cos 2(θ − θ₀)] (exponentially
// distributed about it) and whose tangential forces have the mean
// −f₀ a_t sin 2(θ − θ₀) (plus zero-mean noise).
std::vector<PairForce> sample_contacts(std::size_t n, double ac, double an, double at, double theta0,
                                       std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::exponential_distribution<double> spread(1.0);
    std::normal_distribution<double> noise(0.0, 0.2);
    const double f0 = 2.5;
    std::vector<PairForce> out;
    while (out.size() < n) {
        const double th = std::numbers::pi * u(rng);
        if (u(rng) * (1.0 + ac) > 1.0 + ac * std::cos(2 * (th - theta0))) continue;
        // half the normals point the other way: the same orientation
        const double s = u(rng) < 0.5 ? 1.0 : -1.0;
        PairForce f;
        f.normal = Vec2{s * std::cos(th), s * std::sin(th)};
        f.fn = f0 * (1.0 + an * std::cos(2 * (th - theta0))) * spread(rng);
        f.ft = -f0 * at * std::sin(2 * (th - theta0)) + f0 * noise(rng);
        out.push_back(f);
    }
    return out;
}

double angle_difference(double a, double b) {  // orientations mod π
    double d = std::fmod(std::abs(a - b), std::numbers::pi);
    return std::min(d, std::numbers::pi - d);
}

}  // namespace

TEST_CASE("Anisotropies of sampled contacts come back from the tensors and from the histograms", "[analysis]") {
    struct Case {
        double ac, an, at, theta;
    };
    const double sampling = 0.01;  // a few standard errors at 4e5 contacts
    for (const Case& c : {Case{0.2, 0.4, 0.15, 2.3}, Case{0.1, 0.6, 0.25, 0.4}, Case{0.35, 0.2, 0.05, 1.2}}) {
        const auto forces = sample_contacts(400000, c.ac, c.an, c.at, c.theta, 7);
        const Anisotropy t = anisotropy_from_tensors(forces);
        const Anisotropy h = anisotropy_from_histograms(forces, 36);
        INFO("case a_c " << c.ac << " a_n " << c.an << " a_t " << c.at);
        // the histogram fits and the tensors' exact inversion estimate the model's coefficients
        const FourierAnisotropy fit{h.a_c, h.a_n, h.a_t};
        for (const FourierAnisotropy& a : {t.exact, fit}) {
            CHECK(a.a_c == Approx(c.ac).margin(sampling));
            CHECK(a.a_n == Approx(c.an).margin(sampling));
            CHECK(a.a_t == Approx(c.at).margin(sampling));
        }
        CHECK(t.exact.harmonic_q_over_p() ==
              Approx(0.5 * (c.ac + c.an + c.at) / (1.0 + 0.5 * c.ac * c.an)).margin(sampling));
        CHECK(angle_difference(t.theta_c, c.theta) < 0.05);
        CHECK(angle_difference(t.theta_n, c.theta) < 0.05);
        CHECK(angle_difference(t.theta_t, c.theta) < 0.1);
        CHECK(angle_difference(h.theta_c, c.theta) < 0.05);
        CHECK(angle_difference(h.theta_n, c.theta) < 0.05);
        CHECK(angle_difference(h.theta_t, c.theta) < 0.1);
        // the study's first-order values: a_c + a_n = A(χⁿ), a_c + a_n + a_t = A(χ)
        const double An = (c.ac + c.an) / (1.0 + 0.5 * c.ac * c.an);
        const double A = (c.ac + c.an + c.at) / (1.0 + 0.5 * c.ac * c.an);
        CHECK(t.a_c == Approx(c.ac).margin(sampling));
        CHECK(t.a_n == Approx(An - c.ac).margin(sampling));
        CHECK(t.a_t == Approx(A - An).margin(sampling));
        CHECK(t.harmonic_q_over_p() == Approx(0.5 * A).margin(sampling));
        // the two differ by the model's second-order terms (0.019 to 0.037 here)
        CHECK(t.exact.a_n - t.a_n == Approx(c.an - (An - c.ac)).margin(0.3 * sampling));
    }
    // isotropic contacts: all three vanish
    const auto iso = sample_contacts(400000, 0.0, 0.0, 0.0, 0.0, 8);
    const Anisotropy a = anisotropy_from_tensors(iso);
    CHECK(a.a_c < sampling);
    CHECK(std::abs(a.a_n) < sampling);
    CHECK(std::abs(a.a_t) < sampling);
}

TEST_CASE("First-order anisotropies of a hand-computed set of four contacts", "[analysis]") {
    // normals along x (f_n 3, f_t 0.5, twice) and along y (f_n 1, f_t 0, twice), <f_n> = 2:
    // F = diag(1/2, 1/2), chi_n = diag(1.5, 0.5)/2, chi = chi_n + [[0, 0.125], [0.125, 0]]/2
    // (sym(n (x) t) = [[0, 1/2], [1/2, 0]] for n = x), so A(F) = 0, A(chi_n) = 1 and
    // A(chi) = 4 hypot(0.25, 0.0625) / 1 = hypot(1, 0.25)
    std::vector<PairForce> f(4);
    f[0].normal = f[1].normal = Vec2{1.0, 0.0};
    f[2].normal = f[3].normal = Vec2{0.0, 1.0};
    f[0].fn = f[1].fn = 3.0;
    f[2].fn = f[3].fn = 1.0;
    f[0].ft = f[1].ft = 0.5;
    const Anisotropy a = anisotropy_from_tensors(f);
    CHECK(a.a_c == Approx(0.0).margin(1e-15));
    CHECK(a.a_n == Approx(1.0));
    CHECK(a.a_t == Approx(std::hypot(1.0, 0.25) - 1.0));
    CHECK(a.harmonic_q_over_p() == Approx(0.5 * std::hypot(1.0, 0.25)));
    CHECK(a.exact.a_n == Approx(1.0));  // a_c = 0: the exact and first-order a_n coincide
}

TEST_CASE("Side-side pairs count once in the pair forces, with their resultant", "[analysis]") {
    ContactGroup<Coulomb> g;
    const Vec2 n{0.0, 1.0};
    test::add_hand_pair(g, 0, 1, n, n, {{1.0, 0.2}, {3.0, -0.1}});  // one side–side pair, two points
    test::add_hand_pair(g, 1, 2, n, n, {{0.0, 0.0}});
    test::add_hand_pair(g, 2, 3, n, n, {{2.0, 0.5}});
    const auto f = pair_forces(g, 0.5);
    REQUIRE(f.size() == 2);
    CHECK(f[0].fn == Approx(8.0));
    CHECK(f[0].ft == Approx(0.2));
    CHECK(f[1].fn == Approx(4.0));
}

namespace {
// x from P(x) = C x^(−α) on (0, 1), C e^(β(1−x)) on [1, ∞), by inversion
double sample_piecewise(double alpha, double beta, double u) {
    const double below = 1.0 / (1.0 - alpha), above = 1.0 / beta, total = below + above;
    const double m = u * total;
    if (m < below) return std::pow(m * (1.0 - alpha), 1.0 / (1.0 - alpha));
    return 1.0 - std::log(1.0 - (m - below) / above) / beta;
}
}  // namespace

TEST_CASE("Force PDF: alpha and beta of a known piecewise density come back", "[analysis]") {
    for (auto [alpha, beta] : std::vector<std::pair<double, double>>{{0.3, 1.8}, {-0.2, 1.2}, {0.6, 2.5}}) {
        std::mt19937_64 rng(11);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        ForcePdf pdf;
        for (int k = 0; k < 400000; ++k) pdf.add_normalised(sample_piecewise(alpha, beta, u(rng)));
        const auto fit = pdf.fit();
        INFO("alpha " << alpha << " beta " << beta);
        CHECK(fit.alpha == Approx(alpha).margin(0.03));
        CHECK(fit.beta == Approx(beta).margin(0.04));
        CHECK(fit.alpha_points >= 8);
        CHECK(fit.beta_points >= 8);
    }
    // self-normalised: β = √((1−α)(2−α)) makes the density's mean 1
    const double alpha = 0.3, beta = std::sqrt(0.7 * 1.7);
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    ForcePdf pdf;
    for (int s = 0; s < 40; ++s) {
        std::vector<PairForce> snapshot(10000);
        for (auto& f : snapshot) f.fn = 7.0 * sample_piecewise(alpha, beta, u(rng));
        pdf.add(snapshot);
    }
    const auto fit = pdf.fit();
    CHECK(fit.alpha == Approx(alpha).margin(0.04));
    CHECK(fit.beta == Approx(beta).margin(0.05));
    const auto d = pdf.density({0.0, 1.0, 100.0});
    CHECK(d[0].density * 1.0 + d[1].density * 99.0 == Approx(1.0));
}

TEST_CASE("Force PDF: the batch standard errors of alpha and beta match the spread of independent samples", "[analysis]") {
    // 24 independent samples of 80 000 forces: the standard deviation of their fits
    // is the true standard error of one sample's; each sample's batch estimate
    // (8 parts) must average to it (a batch estimate from 8 parts is itself
    // uncertain by about 1/sqrt(14), 27 %, and 24 of them average to about 6 %)
    const double alpha = 0.3, beta = 1.8;
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> a, b, a_sem, b_sem;
    for (int sample = 0; sample < 24; ++sample) {
        ForcePdf pdf;
        for (int k = 0; k < 80000; ++k) pdf.add_normalised(sample_piecewise(alpha, beta, u(rng)));
        const auto fit = pdf.fit_with_errors({}, 8);
        REQUIRE(fit.batches == 8);
        REQUIRE(std::isfinite(fit.alpha_sem));
        REQUIRE(std::isfinite(fit.beta_sem));
        CHECK(fit.alpha == pdf.fit().alpha);  // the estimate is the whole sample's fit
        a.push_back(fit.alpha), b.push_back(fit.beta), a_sem.push_back(fit.alpha_sem), b_sem.push_back(fit.beta_sem);
    }
    auto sd = [](const std::vector<double>& v) {
        double m = 0.0, ss = 0.0;
        for (double x : v) m += x / static_cast<double>(v.size());
        for (double x : v) ss += (x - m) * (x - m);
        return std::sqrt(ss / static_cast<double>(v.size() - 1));
    };
    auto mean = [](const std::vector<double>& v) {
        double m = 0.0;
        for (double x : v) m += x / static_cast<double>(v.size());
        return m;
    };
    INFO("alpha: sd " << sd(a) << ", mean batch sem " << mean(a_sem) << "; beta: sd " << sd(b) << ", mean batch sem "
                      << mean(b_sem));
    // the spread of 24 fits is itself known to about 15 %
    CHECK(mean(a_sem) == Approx(sd(a)).epsilon(0.4));
    CHECK(mean(b_sem) == Approx(sd(b)).epsilon(0.4));
    // and too few forces per part: no standard error rather than a wrong one
    ForcePdf small;
    for (int k = 0; k < 5000; ++k) small.add_normalised(sample_piecewise(alpha, beta, u(rng)));
    CHECK(small.fit_with_errors({}, 8).batches == 0);
    CHECK(std::isnan(small.fit_with_errors({}, 8).alpha_sem));
}

namespace {
// The 2-core by plain recursive peeling: an oracle independent of Boost.
std::vector<char> peel(std::size_t n, const std::vector<ContactEdge>& edges) {
    std::vector<std::vector<std::uint32_t>> adj(n);
    for (auto [a, b] : edges) {
        if (std::find(adj[a].begin(), adj[a].end(), b) != adj[a].end()) continue;
        adj[a].push_back(b);
        adj[b].push_back(a);
    }
    std::vector<char> out(n, 0);
    for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t i = 0; i < n; ++i) {
            if (out[i]) continue;
            int live = 0;
            for (auto k : adj[i]) live += !out[k];
            if (live < 2) out[i] = 1, changed = true;
        }
    }
    return out;
}
}  // namespace

TEST_CASE("Floating particles: Boost.Graph's 2-core equals recursive peeling", "[analysis]") {
    std::mt19937_64 rng(5);
    for (int trial = 0; trial < 200; ++trial) {
        const std::uint32_t n = 5 + static_cast<std::uint32_t>(rng() % 60);
        const std::size_t m = rng() % (2 * n);
        ContactGroup<Coulomb> pairs;
        std::vector<ContactEdge> all;
        for (std::size_t e = 0; e < m; ++e) {
            std::uint32_t a = rng() % n, b = rng() % n;
            if (a == b) continue;
            if (a > b) std::swap(a, b);
            const double rn = (rng() % 4 == 0) ? 0.0 : 1.0;
            test::add_hand_pair(pairs, a, b, {0.0, 1.0}, {0.0, 1.0}, {{rn, 0.0}});
            if (rn > 0.0) all.emplace_back(a, b);
        }
        // walls: bodies n and n+1, made of a triangle with a ground vertex in the oracle
        ContactGroup<RoughWall> walls;
        for (std::uint32_t i = 0; i < n; ++i) {
            if (rng() % 6 != 0) continue;
            const std::uint32_t wall = n + static_cast<std::uint32_t>(rng() % 2);
            test::add_hand_pair(walls, i, wall, {0.0, 1.0}, {0.0, 1.0}, {{1.0, 0.0, 0.0}});
            all.emplace_back(i, wall);
        }
        all.emplace_back(n, n + 2);
        all.emplace_back(n + 1, n + 2);
        all.emplace_back(n, n + 1);
        const auto oracle = peel(n + 3, all);
        const auto boost_core = floating_particles(n, force_bearing_pairs(pairs), walls);
        for (std::uint32_t i = 0; i < n; ++i) REQUIRE(boost_core[i] == oracle[i]);
    }
}

TEST_CASE("Network picture: one segment per force-bearing pair, two across the boundary", "[analysis][io]") {
    System<Disk> sys;
    sys.box = PeriodicBox{10.0};
    for (Vec2 c : {Vec2{1.0, 1.0}, Vec2{2.0, 1.0}, Vec2{9.5, 1.0}, Vec2{5.0, 5.0}})
        sys.add_particle(Disk{0.5}, Pose{c, 0.0});
    sys.add_wall(HorizontalWall{0.0, 1.0, 0.0});
    sys.add_wall(HorizontalWall{6.0, -1.0, 0.0});
    ContactGroup<Coulomb> pairs;
    auto add = [&](std::uint32_t i, std::uint32_t j, double rn) {
        test::add_hand_pair(pairs, i, j, {0.0, 1.0}, Vec2::Zero(), {{rn, 0.0}});
    };
    add(0, 1, 1.0);
    add(0, 2, 2.0);  // across x = 0
    ContactGroup<RoughWall> walls;
    const auto pic = network_picture(sys, pairs, walls, 1.0);
    REQUIRE(pic.edges.size() == 2);
    CHECK(pic.edges[1].b_image.x() == Approx(-0.5));
    CHECK(pic.edges[1].a_image.x() == Approx(11.0));
    const std::string svg = network_svg(pic);
    const std::regex line("<line ");
    CHECK(std::distance(std::sregex_iterator(svg.begin(), svg.end(), line), std::sregex_iterator()) == 3);
    CHECK(pic.particles[3].floating);  // no contact at all
}
