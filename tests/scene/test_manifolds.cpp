// Contact manifolds: what is counted per pair (z, the pair forces, the
// anisotropies, the stress) does not depend on the order of the rows. A sheared
// cell of squares has side–side pairs (two rows, one manifold) against each
// other and against the walls; shuffling the rows must leave every analysis
// as it was.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <random>

#include "gouge/analysis/anisotropy.hpp"
#include "gouge/analysis/coordination.hpp"
#include "gouge/analysis/stress.hpp"
#include "gouge/scene/shear_cell.hpp"

using namespace gouge;

namespace {

template <class Group>
std::size_t split_manifolds(const Group& g) {  // manifolds whose two rows are not adjacent
    std::size_t split = 0;
    for (std::size_t c = 0; c < g.size(); ++c) {
        const bool two = g.manifolds[g.manifold[c]].count == 2;
        const bool next_same = c + 1 < g.size() && g.manifold[c + 1] == g.manifold[c];
        const bool prev_same = c > 0 && g.manifold[c - 1] == g.manifold[c];
        split += two && !next_same && !prev_same;
    }
    return split / 2;
}

}  // namespace

TEST_CASE("Shuffled contact rows give the same analysis: the analysis reads manifolds", "[scene][manifold]") {
    ShearCellSettings s;
    s.particles = 150;
    s.seed = 2;
    s.max_iterations = 300;  // any state with side-side pairs will do: capped solves, a fraction of the time
    ShearCell<RegularPolygon<4>, Coulomb> cell(s, Coulomb(0.4));
    cell.compact();
    cell.start_shear();
    for (int k = 0; k < 30; ++k) cell.step();
    const double h = cell.dt();
    const auto& pairs = cell.stepper().pair_contacts();
    const auto& walls = cell.stepper().wall_contacts();
    std::size_t side_side = 0;
    for (const auto& m : pairs.manifolds) side_side += m.count == 2;
    REQUIRE(side_side > 10);
    REQUIRE(pairs.manifold.size() == pairs.size());
    // the Delassus blocks are exactly symmetric (a local solve may read either triangle)
    auto asymmetric_blocks = [](const auto& g) {
        std::size_t n = 0;
        for (const auto& r : g.rows) {
            constexpr int D = std::tuple_size_v<decltype(r.R)>;
            for (int p = 0; p < D; ++p)
                for (int q = p + 1; q < D; ++q) n += r.W[p * D + q] != r.W[q * D + p];
        }
        return n;
    };
    CHECK(asymmetric_blocks(pairs) == 0);
    CHECK(asymmetric_blocks(walls) == 0);

    auto shuffled_pairs = pairs;
    auto shuffled_walls = walls;
    std::mt19937 rng(7);
    {
        std::vector<std::uint32_t> order(shuffled_pairs.size());
        std::iota(order.begin(), order.end(), 0u);
        std::shuffle(order.begin(), order.end(), rng);
        shuffled_pairs.permute(order);
    }
    {
        std::vector<std::uint32_t> order(shuffled_walls.size());
        std::iota(order.begin(), order.end(), 0u);
        std::reverse(order.begin(), order.end());
        shuffled_walls.permute(order);
    }
    REQUIRE(split_manifolds(shuffled_pairs) > 5);  // the shuffle separates the points of many pairs

    const auto forces = pair_forces(pairs, h), shuffled_forces = pair_forces(shuffled_pairs, h);
    REQUIRE(forces.size() == shuffled_forces.size());
    REQUIRE(forces.size() < pairs.size());  // two-point pairs count once
    for (std::size_t k = 0; k < forces.size(); ++k) {
        CHECK(forces[k].i == shuffled_forces[k].i);
        CHECK(forces[k].j == shuffled_forces[k].j);
        CHECK(forces[k].fn == shuffled_forces[k].fn);
        CHECK(forces[k].ft == shuffled_forces[k].ft);
        CHECK(forces[k].normal == shuffled_forces[k].normal);
        CHECK(forces[k].branch == shuffled_forces[k].branch);
    }
    CHECK(force_bearing_pairs(pairs) == force_bearing_pairs(shuffled_pairs));
    const auto z = coordination(cell.system().particle_count(), pairs, walls);
    const auto zs = coordination(cell.system().particle_count(), shuffled_pairs, shuffled_walls);
    CHECK(z.z == zs.z);
    CHECK(z.z_backbone == zs.z_backbone);
    CHECK(z.floating_fraction == zs.floating_fraction);
    const auto a = anisotropy_from_tensors(forces), as = anisotropy_from_tensors(shuffled_forces);
    CHECK(a.a_c == as.a_c);
    CHECK(a.a_n == as.a_n);
    CHECK(a.a_t == as.a_t);
    // the stress sums per point: the same up to the order of the sum
    const double V = cell.width() * cell.thickness();
    const Tensor2 sigma = stress_tensor(h, V, pairs, walls);
    const Tensor2 shuffled_sigma = stress_tensor(h, V, shuffled_pairs, shuffled_walls);
    CHECK(shuffled_sigma.xx == Approx(sigma.xx).epsilon(1e-12));
    CHECK(shuffled_sigma.xy == Approx(sigma.xy).epsilon(1e-12));
    CHECK(shuffled_sigma.yx == Approx(sigma.yx).epsilon(1e-12));
    CHECK(shuffled_sigma.yy == Approx(sigma.yy).epsilon(1e-12));
}

TEST_CASE("A permutation of contact rows must name every row once", "[scene][manifold]") {
    ContactGroup<Coulomb> g;
    ContactManifold m;
    ContactFrame f;
    f.i = 0;
    f.j = 1;
    m.push(f);
    f.feature = 1;
    m.push(f);
    g.manifolds.push_back(m);
    std::vector<BodyMotion> motion(2);
    g.build_rows(Coulomb(0.4), motion, 0.1, 0.0);
    REQUIRE(g.size() == 2);
    const std::vector<std::uint32_t> repeated{0, 0}, short_one{1}, swapped{1, 0};
    CHECK_THROWS_AS(g.permute(repeated), Error);
    CHECK_THROWS_AS(g.permute(short_one), Error);
    g.permute(swapped);
    CHECK(g.key[0] == contact_key(0, 1, 1));
    CHECK(g.manifold == std::vector<std::uint32_t>{0, 0});
}
