// The polygon narrow phase against Boost.Geometry as an independent oracle:
// overlap verdicts, gaps of separated pairs, contact points on both
// boundaries, areas; and the limit of many sides.
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/linestring.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <catch2/catch.hpp>
#include <numbers>
#include <random>

#include "gouge/collide/disk_disk.hpp"
#include "gouge/collide/polygon_polygon.hpp"

namespace bg = boost::geometry;
using namespace gouge;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint, false>;  // counter-clockwise
using BLine = bg::model::linestring<BPoint>;

namespace {

template <int N>
BPolygon to_boost(const RegularPolygon<N>& s, const Pose& p) {
    BPolygon poly;
    for (int k = 0; k <= N; ++k) {
        const Vec2 v = s.vertex(p, k % N);
        bg::append(poly.outer(), BPoint(v.x(), v.y()));
    }
    return poly;
}

template <int N>
BLine boundary(const RegularPolygon<N>& s, const Pose& p) {
    BLine l;
    for (int k = 0; k <= N; ++k) {
        const Vec2 v = s.vertex(p, k % N);
        bg::append(l, BPoint(v.x(), v.y()));
    }
    return l;
}

struct Tally {
    int pairs = 0, overlapping = 0, separated = 0, side_side = 0, beyond = 0;
};

template <int NA, int NB>
void check_pairs(std::uint64_t seed, int trials, Tally& tally) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int t = 0; t < trials; ++t) {
        const RegularPolygon<NA> a{0.3 + 0.9 * u(rng)};
        const RegularPolygon<NB> b{0.3 + 0.9 * u(rng)};
        Pose pa{{u(rng), u(rng)}, 2 * std::numbers::pi * u(rng)};
        Pose pb;
        const int kind = t % 4;
        if (kind == 3) {  // near-parallel faces: side of b facing side 0 of a, small tilt and offset
            const Vec2 n = detail::PolygonFrame<NA>(a, pa).n[0];
            const double tilt = (u(rng) - 0.5) * 1e-3, gap = (u(rng) - 0.3) * 0.02;
            const double ang = std::atan2(-n.y(), -n.x()) + tilt;  // b's side normal must point along −n
            pb.theta = ang - std::numbers::pi / NB;
            const Vec2 mid = 0.5 * (a.vertex(pa, 0) + a.vertex(pa, 1));
            const Vec2 along = perp(n) * (u(rng) - 0.5) * a.side_length();
            pb.x = mid + along + (gap + b.apothem()) * n;
        } else {
            const double dir = 2 * std::numbers::pi * u(rng);
            // distances from deep overlap to just beyond touching, and near-touching (kind 2)
            double dist = (a.radius + b.radius) * (kind == 2 ? 0.7 + 0.35 * u(rng) : 0.3 + 0.8 * u(rng));
            pb = Pose{pa.x + dist * Vec2(std::cos(dir), std::sin(dir)), 2 * std::numbers::pi * u(rng)};
        }
        ContactManifold fp;
        const double alert = 0.1 * (a.radius + b.radius);
        collide(a, pa, b, pb, alert, fp);
        const BPolygon A = to_boost(a, pa), B = to_boost(b, pb);
        const bool boost_overlap = bg::intersects(A, B);
        const double boost_distance = bg::distance(A, B);
        INFO("N " << NA << "/" << NB << " trial " << t << " kind " << kind << " distance " << boost_distance);
        if (boost_distance >= alert * (1 + 1e-9)) {  // beyond the alert distance: no contact
            CHECK(fp.count == 0);
            ++tally.beyond;
            continue;
        }
        REQUIRE(fp.count >= 1);
        double min_gap = INFINITY;
        for (int k = 0; k < fp.count; ++k) {
            const auto& f = fp.point[k];
            min_gap = std::min(min_gap, f.gap);
            CHECK(std::abs(f.normal.norm() - 1.0) < 1e-12);
            // witness points: c + g/2 n on a's boundary (a is body i), c − g/2 n on b's
            const Vec2 c = pa.x + f.lever_i;
            CHECK((pb.x + f.lever_j - c).norm() < 1e-12);
            const Vec2 wi = c + 0.5 * f.gap * f.normal, wj = c - 0.5 * f.gap * f.normal;
            const double tol = 1e-9 * (a.radius + b.radius);
            CHECK(bg::distance(BPoint(wi.x(), wi.y()), boundary(a, pa)) < tol);
            CHECK(bg::distance(BPoint(wj.x(), wj.y()), boundary(b, pb)) < tol);
        }
        const bool ours_overlap = min_gap < 0.0;
        const bool touching = std::abs(min_gap) < 1e-12;
        if (!touching) CHECK(ours_overlap == boost_overlap);
        if (!boost_overlap) CHECK(min_gap == Approx(boost_distance).epsilon(1e-9).margin(1e-12));
        ++tally.pairs;
        tally.overlapping += boost_overlap;
        tally.separated += !boost_overlap;
        tally.side_side += fp.count == 2;
    }
}

}  // namespace

TEST_CASE("Polygon narrow phase agrees with Boost.Geometry", "[collide][polygon]") {
    Tally t;
    check_pairs<3, 3>(1, 2000, t);
    check_pairs<3, 4>(2, 2000, t);
    check_pairs<4, 4>(3, 2000, t);
    check_pairs<5, 8>(4, 2000, t);
    check_pairs<6, 6>(5, 2000, t);
    check_pairs<8, 8>(6, 2000, t);
    check_pairs<3, 20>(7, 2000, t);
    check_pairs<12, 60>(8, 1000, t);
    check_pairs<60, 60>(9, 1000, t);
    CHECK(t.overlapping > 1000);
    CHECK(t.separated > 1000);
    CHECK(t.side_side > 1000);
    CHECK(t.beyond > 1000);
    WARN("pairs " << t.pairs << ": overlapping " << t.overlapping << ", separated " << t.separated << ", side-side "
                  << t.side_side << ", beyond alert " << t.beyond);
}

TEST_CASE("Polygon areas agree with Boost.Geometry and inertia with closed forms", "[shape][polygon]") {
    const Pose p{{0.3, -0.2}, 0.7};
    auto check = [&](auto shape) {
        CHECK(shape.area() == Approx(bg::area(to_boost(shape, p))).epsilon(1e-12));
    };
    check(RegularPolygon<3>{0.8});
    check(RegularPolygon<4>{1.1});
    check(RegularPolygon<7>{0.5});
    check(RegularPolygon<60>{0.9});
    CHECK(RegularPolygon<4>{1.0}.inertia_per_mass() == Approx(1.0 / 3.0));  // square, R = 1: side² / 6
    CHECK(RegularPolygon<4>{1.0}.area() == Approx(2.0));
}

TEST_CASE("Regular polygons with many sides approach the disk", "[shape][polygon]") {
    const RegularPolygon<60> big{0.5};
    const Disk disk{0.5};
    const double deviation = 1.0 - std::cos(std::numbers::pi / 60);  // (R − apothem)/R
    CHECK(big.area() == Approx(disk.area()).epsilon(2 * deviation));
    CHECK(big.inertia_per_mass() == Approx(disk.inertia_per_mass()).epsilon(4 * deviation));
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int t = 0; t < 500; ++t) {
        const RegularPolygon<60> a{0.3 + 0.5 * u(rng)}, b{0.3 + 0.5 * u(rng)};
        const double dir = 2 * std::numbers::pi * u(rng);
        const double dist = (a.radius + b.radius) * (0.97 + 0.05 * u(rng));
        const Pose pa{{0, 0}, 2 * std::numbers::pi * u(rng)};
        const Pose pb{dist * Vec2(std::cos(dir), std::sin(dir)), 2 * std::numbers::pi * u(rng)};
        ContactManifold fp, fd;
        collide(a, pa, b, pb, 1.0, fp);
        collide(Disk{a.radius}, pa, Disk{b.radius}, pb, 1.0, fd);
        REQUIRE(fp.count >= 1);
        REQUIRE(fd.count == 1);
        double gap = INFINITY;
        Vec2 n(0, 0);
        for (int k = 0; k < fp.count; ++k) {
            gap = std::min(gap, fp.point[k].gap);
            n += fp.point[k].normal;
        }
        n.normalize();
        const double scale = (a.radius + b.radius) * deviation;
        CHECK(gap >= fd.point[0].gap - 1e-12);  // inscribed in the disks
        CHECK(gap <= fd.point[0].gap + 1.01 * scale);
        CHECK(n.dot(fd.point[0].normal) > std::cos(2.0 * std::numbers::pi / 60));
    }
}

TEST_CASE("Separated polygons whose nearest point is a corner near a side get the clipped ends too", "[collide][polygon]") {
    // A corner near the other square's side: the nearest point is not a clipped
    // end of the incident side, so the gap is the exact distance d; the incident
    // side's clipped ends within the alert are further points with the reference
    // side's normal (their gaps to the line, ≥ d), the one nearest the line first.
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const RegularPolygon<4> a{0.5}, b{0.5};
    const double alert = 0.1;
    int second = 0, third = 0, vertex_vertex = 0;
    for (int t = 0; t < 20000; ++t) {
        const double dir = 2 * std::numbers::pi * u(rng), dist = 0.72 + 0.35 * u(rng);
        const Pose pa{{0, 0}, 2 * std::numbers::pi * u(rng)};
        const Pose pb{dist * Vec2(std::cos(dir), std::sin(dir)), 2 * std::numbers::pi * u(rng)};
        ContactManifold m;
        collide(a, pa, b, pb, alert, m);
        const double d = bg::distance(to_boost(a, pa), to_boost(b, pb));
        if (m.count < 2 || d <= 0.0) continue;
        // facing sides (both clipped ends, one normal) are not these pairs
        if ((m.point[0].normal - m.point[1].normal).norm() < 1e-9) continue;
        ++second;
        third += m.count == 3;
        INFO("trial " << t);
        const auto& nearest = m.point[0];
        CHECK(nearest.gap == Approx(d).epsilon(1e-9));
        for (int k = 1; k < m.count; ++k) {
            CHECK(m.point[k].gap < alert);
            CHECK(m.point[k].gap >= nearest.gap);
            CHECK(m.point[k].gap >= m.point[k - 1].gap - 1e-15);  // the end nearest the line first
            CHECK((m.point[k].lever_i - nearest.lever_i).norm() > 1e-6);
            CHECK((m.point[k].normal - m.point[1].normal).norm() < 1e-12);  // the reference side's
        }
        // the nearest features are corner and corner: the gap's normal is no side's normal
        bool side_normal = false;
        for (int k = 0; k < 4; ++k)
            for (const Pose* p : {&pa, &pb})
                side_normal |= std::abs(std::abs(RegularPolygon<4>::side_normal(*p, k).dot(nearest.normal)) - 1.0) < 1e-9;
        vertex_vertex += side_normal ? 0 : 1;
    }
    CHECK(second > 20);  // 70 of these 20000 draws
    CHECK(third > 0);
    CHECK(third < second);
    CHECK(vertex_vertex >= second - 1);  // all of them here; 596 of 597 in 200 000 draws at this alert
}

TEST_CASE("A square rocking on a corner of another keeps the corner it lands on", "[collide][polygon]") {
    // Two squares of a sheared packing (1000 squares, Lees–Edwards, seed 2, at
    // the end of step 4876), touching corner to corner 6e-4 apart and turning
    // 0.49 rad per unit time against each other: b rocks on its corner, and its
    // other corner on that side is 0.056 from a's side, where it lands two steps
    // later. Without that corner as a point, the pair closed 0.035 within a step.
    const RegularPolygon<4> a{0.399451105}, b{0.37593139};
    const Pose pa{{0.77861604, 14.0903693}, 5.88313133}, pb{{0.95231084, 13.5400945}, 5.77849631};
    const BPolygon A = to_boost(a, pa), B = to_boost(b, pb);
    const double d = bg::distance(A, B);
    REQUIRE(d == Approx(6e-4).margin(1e-4));
    double landing = INFINITY;  // b's corner nearest a's side line, other than the touching one
    Vec2 corner(0.0, 0.0);
    const Vec2 n = RegularPolygon<4>::side_normal(pa, RegularPolygon<4>::side_facing(pa, pb.x - pa.x));
    for (int k = 0; k < 4; ++k) {
        const Vec2 v = b.vertex(pb, k);
        const double g = bg::distance(BPoint(v.x(), v.y()), A);
        if (g > 10 * d && g < landing) {
            landing = g;
            corner = v;
        }
    }
    REQUIRE(landing == Approx(0.056).margin(0.001));
    ContactManifold m;
    collide(a, pa, b, pb, 0.08, m);  // the pair's swept alert at that step is about 0.09
    REQUIRE(m.count == 3);
    CHECK(m.point[0].gap == Approx(d).epsilon(1e-9));
    const ContactFrame& far = m.point[2];
    const Vec2 c = pa.x + far.lever_i, on_b = c - 0.5 * far.gap * far.normal;
    CHECK((on_b - corner).norm() < 1e-9);  // the landing corner itself
    CHECK(far.gap == Approx(landing).epsilon(1e-9));  // its distance to a's side
    CHECK(std::abs(std::abs(far.normal.dot(n)) - 1.0) < 1e-12);  // along a's side normal
    ContactManifold nearer;
    collide(a, pa, b, pb, 0.05, nearer);  // the corner beyond the alert: two points
    CHECK(nearer.count == 2);
}

TEST_CASE("Polygon against a wall: one vertex or a resting side's two", "[collide][polygon]") {
    ContactManifold fp;
    const RegularPolygon<4> sq{std::sqrt(0.5)};  // unit square
    collide(sq, Pose{{0.0, 0.5}, std::numbers::pi / 4}, HorizontalWall{0.0, 1.0, 0.0}, 0.02, fp);
    REQUIRE(fp.count == 2);
    CHECK(fp.point[0].gap == Approx(0.0).margin(1e-12));
    CHECK(fp.point[1].gap == Approx(0.0).margin(1e-12));
    CHECK(std::abs(fp.point[0].lever_i.x() - fp.point[1].lever_i.x()) == Approx(1.0));
    ContactManifold tilted;
    collide(sq, Pose{{0.0, 0.72}, 0.0}, HorizontalWall{0.0, 1.0, 0.0}, 0.02, tilted);  // on a corner
    REQUIRE(tilted.count == 1);
    CHECK(tilted.point[0].gap == Approx(0.72 - std::sqrt(0.5)));
}

namespace {
template <int N>
void check_area_between_against_boost(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 300; ++trial) {
        const RegularPolygon<N> s{0.5 + 0.4 * std::abs(u(rng))};
        const Pose p{Vec2{u(rng), u(rng)}, 3.0 * u(rng)};
        double lo = 1.2 * u(rng), hi = 1.2 * u(rng);
        if (lo > hi) std::swap(lo, hi);
        bg::model::box<BPoint> band(BPoint(-5.0, lo), BPoint(5.0, hi));
        std::vector<BPolygon> cut;
        bg::intersection(to_boost(s, p), band, cut);
        double oracle = 0.0;
        for (const auto& c : cut) oracle += bg::area(c);
        INFO(N << "-gon, trial " << trial);
        REQUIRE(s.area_between(p, lo, hi) == Approx(oracle).margin(1e-12));
    }
    const RegularPolygon<N> s{0.7};
    CHECK(s.area_between(Pose{Vec2{0.0, 0.0}, 0.3}, -1.0, 1.0) == Approx(s.area()));
    CHECK(s.area_between(Pose{Vec2{0.0, 0.0}, 0.3}, 0.8, 1.0) == 0.0);
}
}  // namespace

TEST_CASE("Area of a polygon between two horizontal lines against Boost.Geometry's intersection", "[geometry]") {
    std::mt19937_64 rng(11);
    check_area_between_against_boost<3>(rng);
    check_area_between_against_boost<4>(rng);
    check_area_between_against_boost<8>(rng);
    check_area_between_against_boost<30>(rng);
}

TEST_CASE("Area of a disk between two horizontal lines: segments in closed form", "[geometry]") {
    const Disk d{1.0};
    const Pose p{Vec2{0.3, 2.0}, 0.0};
    CHECK(d.area_between(p, 2.0, 5.0) == Approx(0.5 * std::numbers::pi));    // upper half
    CHECK(d.area_between(p, -5.0, 5.0) == Approx(std::numbers::pi));
    CHECK(d.area_between(p, 3.5, 5.0) == 0.0);
    // the segment above y = 2.5 (height 1/2 above the centre): acos(1/2) − (1/2)(√3/2)
    CHECK(d.area_between(p, 2.5, 9.0) == Approx(std::acos(0.5) - 0.25 * std::sqrt(3.0)));
    // a 4096-gon inscribed in the disk approaches it from below (Boost.Geometry's area)
    BPolygon fine;
    for (int k = 0; k <= 4096; ++k) {
        const double a = 2.0 * std::numbers::pi * (k % 4096) / 4096;
        bg::append(fine.outer(), BPoint(0.3 + std::cos(a), 2.0 + std::sin(a)));
    }
    std::vector<BPolygon> cut;
    bg::intersection(fine, bg::model::box<BPoint>(BPoint(-5.0, 1.6), BPoint(5.0, 2.7)), cut);
    double oracle = 0.0;
    for (const auto& c : cut) oracle += bg::area(c);
    CHECK(d.area_between(p, 1.6, 2.7) == Approx(oracle).epsilon(1e-5));
}
