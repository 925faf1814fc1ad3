// Stress, invariants, coordination, statistics and the size distribution.
#include <catch2/catch.hpp>
#include <numbers>
#include <numeric>
#include <random>

#include "gouge/analysis/coordination.hpp"
#include "gouge/analysis/block_average.hpp"
#include "gouge/analysis/steady_state.hpp"
#include "gouge/analysis/stress.hpp"
#include "gouge/law/coulomb.hpp"
#include "gouge/law/rough_wall.hpp"
#include "gouge/scene/packing.hpp"
#include "gouge/scene/size_distribution.hpp"
#include "support/hand_contacts.hpp"

using namespace gouge;

using test::add_hand_pair;

TEST_CASE("Stress of a hand-made configuration equals the hand-computed tensor", "[analysis]") {
    ContactGroup<Coulomb> g;
    // n = (1, 0), t = (0, 1): f = (2, 0.5)/h, l = (1, 0)
    add_hand_pair(g, 0, 1, {1.0, 0.0}, {1.0, 0.0}, {{2.0, 0.5}});
    // n = (0, 1), t = (−1, 0): f = (−1, 3)/h, l = (0, 2)
    add_hand_pair(g, 1, 2, {0.0, 1.0}, {0.0, 2.0}, {{3.0, 1.0}});
    const double h = 0.5, V = 4.0;
    const Tensor2 s = stress_tensor(h, V, g);
    // (1/V)(1/h)[(2,0.5)⊗(1,0) + (−1,3)⊗(0,2)] = [[1, −1], [0.25, 3]]
    CHECK(s.xx == Approx(1.0));
    CHECK(s.xy == Approx(-1.0));
    CHECK(s.yx == Approx(0.25));
    CHECK(s.yy == Approx(3.0));
}

TEST_CASE("Stress invariants of a rotated diagonal tensor", "[analysis]") {
    const double a = std::numbers::pi / 6, c = std::cos(a), s = std::sin(a);
    // R diag(3, 1) Rᵀ
    Tensor2 t{3 * c * c + s * s, 2 * c * s, 2 * c * s, 3 * s * s + c * c};
    const auto v = invariants(t);
    CHECK(v.p == Approx(2.0));
    CHECK(v.q == Approx(1.0));
    CHECK(v.q_over_p == Approx(0.5));
    CHECK(v.angle == Approx(a));
    CHECK(v.asymmetry == Approx(0.0).margin(1e-15));
    t.xy += 0.1;
    t.yx -= 0.1;
    CHECK(invariants(t).asymmetry == Approx(0.2 / (4 * c * s)));
}

TEST_CASE("Coordination and floating particles (recursive removal)", "[analysis]") {
    // a triangle 0-1-2 carrying force, a chain 2-3-4 hanging off it, 5 alone, 6 on a wall with one contact to 0
    ContactGroup<Coulomb> pairs;
    for (auto [i, j] : std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {0, 2}, {2, 3}, {3, 4}, {0, 6}})
        add_hand_pair(pairs, i, j, {1.0, 0.0}, {1.0, 0.0}, {{1.0, 0.0}});
    add_hand_pair(pairs, 4, 5, {1.0, 0.0}, {1.0, 0.0}, {{0.0, 0.0}});  // no force: not a contact
    ContactGroup<RoughWall> walls;
    add_hand_pair(walls, 6, 7, {0.0, 1.0}, {0.0, 1.0}, {{1.0, 0.0, 0.0}});
    const auto z = coordination(7, pairs, walls);
    CHECK(z.z == Approx(2.0 * 6 / 7));
    // 4 has one contact -> floats, then 3 -> floats; 5 floats; 0,1,2,6 stay (6: wall + 0)
    CHECK(z.floating_fraction == Approx(3.0 / 7));
    CHECK(z.z_backbone == Approx(2.0 * 4 / 4));
}

TEST_CASE("Steady-state statistics over the last half", "[analysis]") {
    const std::vector<double> strain{0.0, 0.5, 1.0, 1.5, 2.0}, v{10.0, 10.0, 1.0, 2.0, 3.0};
    const auto m = statistics_from(strain, v, 1.0);
    CHECK(m.samples == 3);
    CHECK(m.mean == Approx(2.0));
    CHECK(m.std == Approx(std::sqrt(2.0 / 3.0)));
    // a window [from, to): the upper bound excluded
    const auto w = statistics_from(strain, v, 0.5, 1.5);
    CHECK(w.samples == 2);
    CHECK(w.mean == Approx(5.5));
}

TEST_CASE("Block averaging: the standard error of AR(1) series against its closed form", "[analysis]") {
    // x_k = phi x_(k-1) + e_k: var(mean) -> (sigma_x^2 / n) (1 + phi) / (1 - phi)
    for (const double phi : {0.0, 0.5, 0.9, 0.98}) {
        const std::size_t n = std::size_t{1} << 17;
        const double g_true = (1.0 + phi) / (1.0 - phi);
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
            std::mt19937_64 rng(seed);
            std::normal_distribution<double> e(0.0, 1.0);
            std::vector<double> x(n);
            double y = e(rng) / std::sqrt(1.0 - phi * phi);  // from the stationary distribution
            for (auto& v : x) v = y = phi * y + e(rng);
            const auto b = block_average(x);
            const double sem_true = std::sqrt(g_true / ((1.0 - phi * phi) * static_cast<double>(n)));
            INFO("phi " << phi << " seed " << seed << " sem " << b.sem << " true " << sem_true << " g " << b.inefficiency);
            CHECK(b.plateau);
            CHECK(b.sem == Approx(sem_true).epsilon(0.2));
            CHECK(b.inefficiency == Approx(g_true).epsilon(0.4));
        }
    }
    // the error of the standard error: the spread of sem over independent series
    {
        const std::size_t n = std::size_t{1} << 15;
        std::vector<double> sems, errors;
        for (std::uint64_t seed = 11; seed <= 42; ++seed) {
            std::mt19937_64 rng(seed);
            std::normal_distribution<double> e(0.0, 1.0);
            std::vector<double> x(n);
            double y = e(rng) / std::sqrt(1.0 - 0.81);
            for (auto& v : x) v = y = 0.9 * y + e(rng);
            const auto b = block_average(x);
            CHECK(b.sem_error == Approx(b.sem / std::sqrt(2.0 * (static_cast<double>(n / b.block) - 1.0))));
            sems.push_back(b.sem);
            errors.push_back(b.sem_error);
        }
        double mean = 0.0, spread = 0.0, error = 0.0;
        for (std::size_t k = 0; k < sems.size(); ++k) mean += sems[k] / double(sems.size());
        for (std::size_t k = 0; k < sems.size(); ++k) {
            spread += (sems[k] - mean) * (sems[k] - mean) / double(sems.size() - 1);
            error += errors[k] / double(sems.size());
        }
        INFO("spread of sem " << std::sqrt(spread) << ", mean sem_error " << error);
        CHECK(std::sqrt(spread) > 0.5 * error);
        CHECK(std::sqrt(spread) < 2.0 * error);
    }
    // a constant series has no error; a short correlated one says it found no plateau
    CHECK(block_average(std::vector<double>(100, 3.0)).sem == 0.0);
    std::vector<double> ramp(64);
    for (std::size_t k = 0; k < ramp.size(); ++k) ramp[k] = static_cast<double>(k);
    const auto r = block_average(ramp);
    CHECK_FALSE(r.plateau);
    CHECK(r.sem > 3.0 * r.naive_sem);
}

TEST_CASE("Uniform-by-volume-fraction sizes: equal area per diameter class", "[scene]") {
    const UniformByVolumeFraction dist(0.6, 2.4);
    CHECK(dist.quantile(0.0) == Approx(0.6));
    CHECK(dist.quantile(1.0) == Approx(2.4));
    std::mt19937_64 rng(1);
    const int n = 400000, classes = 6;
    std::vector<double> area(classes, 0.0);
    double sum = 0.0, sum2 = 0.0;
    for (int k = 0; k < n; ++k) {
        const double d = dist(rng);
        sum += d;
        sum2 += d * d;
        const int c = std::min(classes - 1, static_cast<int>((d - 0.6) / (1.8 / classes)));
        area[c] += d * d;
    }
    const double total = std::accumulate(area.begin(), area.end(), 0.0);
    for (double a : area) CHECK(a / total == Approx(1.0 / classes).epsilon(0.02));
    CHECK(sum / n == Approx(dist.number_mean()).epsilon(2e-3));
    CHECK(sum2 / n == Approx(dist.mean_square()).epsilon(3e-3));
}

TEST_CASE("Random placement is free of overlaps and periodic-aware", "[scene]") {
    std::mt19937_64 rng(4);
    const UniformByVolumeFraction dist(0.6, 2.4);
    std::vector<double> d(500);
    for (double& x : d) x = dist(rng);
    double H = 0.0;
    const double L = 25.0;
    const auto c = random_placement(d, L, 0.5, rng, H);
    const PeriodicBox box{L};
    for (std::size_t i = 0; i < d.size(); ++i) {
        CHECK(c[i].y() - 0.5 * d[i] >= 0.0);
        CHECK(c[i].y() + 0.5 * d[i] <= H);
        for (std::size_t j = i + 1; j < d.size(); ++j)
            REQUIRE(box.minimum_image(c[i] - c[j]).norm() >= 0.5 * (d[i] + d[j]));
    }
}
