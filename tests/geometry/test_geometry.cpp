// Broad phase against brute force, periodic images, disk frames.
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>
#include <set>

#include "support/all_pairs.hpp"
#include "gouge/broadphase/grid.hpp"
#include "gouge/collide/disk_disk.hpp"
#include "gouge/collide/wall.hpp"

using namespace gouge;

TEST_CASE("Cell grid finds exactly the brute-force pairs, periodic or not", "[broadphase]") {
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 40; ++trial) {
        const bool periodic = trial % 2 == 0;
        const double L = 6.0 + 30.0 * u(rng);
        const std::size_t n = 20 + static_cast<std::size_t>(400 * u(rng));
        std::vector<Vec2> x(n);
        std::vector<double> r(n);
        for (std::size_t i = 0; i < n; ++i) {
            r[i] = 0.3 + 0.9 * u(rng) * u(rng);
            x[i] = Vec2(periodic ? L * u(rng) : -5 + L * u(rng), 20.0 * u(rng));
        }
        const PeriodicBox box = periodic ? PeriodicBox{L} : PeriodicBox{};
        const double alert = 0.1 * u(rng);
        std::set<std::pair<std::uint32_t, std::uint32_t>> grid_pairs, brute_pairs;
        std::size_t visits = 0;
        CellGrid grid;
        grid.build(x, r, box, alert);
        grid.for_each_pair([&](std::uint32_t i, std::uint32_t j, const Vec2& d) {
            REQUIRE(i < j);
            REQUIRE((d - box.minimum_image(x[i] - x[j])).norm() < 1e-12);
            grid_pairs.insert({i, j});
            ++visits;
        });
        for_each_pair_brute_force(std::span<const Vec2>(x), std::span<const double>(r), box, alert,
                                  [&](std::uint32_t i, std::uint32_t j, const Vec2&) { brute_pairs.insert({i, j}); });
        INFO("trial " << trial << " L " << L << " n " << n);
        CHECK(visits == grid_pairs.size());  // no pair twice
        CHECK(grid_pairs == brute_pairs);
        CHECK(!brute_pairs.empty());
    }
}

TEST_CASE("Periodic box: wrap and minimum image", "[core]") {
    const PeriodicBox b{10.0};
    CHECK(b.wrap(10.0) == 0.0);
    CHECK(b.wrap(-0.5) == Approx(9.5));
    CHECK(b.wrap(23.0) == Approx(3.0));
    CHECK(b.wrap(-1e-18) < 10.0);
    CHECK(b.minimum_image(Vec2(9.0, 1.0)).x() == Approx(-1.0));
    CHECK(b.minimum_image(Vec2(-9.0, 1.0)).x() == Approx(1.0));
    CHECK(b.minimum_image(Vec2(4.0, 1.0)).x() == Approx(4.0));
    CHECK(!PeriodicBox{}.periodic());
}

TEST_CASE("Disk-disk frame: normal, gap, levers and branch", "[collide]") {
    ContactManifold fp;
    collide(Disk{0.5}, Pose{{1.0, 2.0}, 0.0}, Disk{0.3}, Pose{{1.0 - 0.6, 2.0 + 0.8}, 0.0}, 0.3, fp);
    REQUIRE(fp.count == 1);
    const auto& f = fp.point[0];
    CHECK(f.normal.x() == Approx(0.6));
    CHECK(f.normal.y() == Approx(-0.8));
    CHECK(f.gap == Approx(1.0 - 0.8));
    CHECK(f.branch.norm() == Approx(1.0));
    // the contact point is the same seen from both centres
    const Vec2 ci = Vec2(1.0, 2.0) + f.lever_i, cj = Vec2(0.4, 2.8) + f.lever_j;
    CHECK((ci - cj).norm() < 1e-14);
    ContactManifold none;
    collide(Disk{0.5}, Pose{{0.0, 0.0}, 0.0}, Disk{0.5}, Pose{{1.2, 0.0}, 0.0}, 0.1, none);
    CHECK(none.count == 0);
}

TEST_CASE("Disk-wall frames: both facings", "[collide]") {
    ContactManifold fp;
    collide(Disk{0.5}, Pose{{3.0, 0.51}, 0.0}, HorizontalWall{0.0, 1.0, 0.0}, 0.02, fp);
    collide(Disk{0.5}, Pose{{3.0, 9.55}, 0.0}, HorizontalWall{10.0, -1.0, 0.0}, 0.02, fp);
    REQUIRE(fp.count == 2);
    CHECK(fp.point[0].gap == Approx(0.01));
    CHECK(fp.point[0].normal.y() == 1.0);
    CHECK(fp.point[0].branch.y() == Approx(0.505));
    CHECK(fp.point[0].rolling_arm == Approx(1.02));
    CHECK(fp.point[1].gap == Approx(0.05 - 0.1));
    CHECK(fp.point[1].normal.y() == -1.0);
}
