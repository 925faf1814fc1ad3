#pragma once
// Narrow phase between regular polygons (docs/method.md, "Contacts"), and of a polygon
// against a wall.
//
// 1. Separating axes: for every side of either polygon, the separation of the
//    other polygon's support vertex from that side's line; the side with the
//    largest separation s is the reference side (ties favour body i). s > alert:
//    no contact.
// 2. The incident side is the other polygon's side most anti-parallel to the
//    reference normal; it is clipped to the reference side's extent (after
//    Box2D's clipping of incident edges).
// 3. The clipped end points closer than `alert` to the reference line are the
//    contact points: two of them make a side–side contact (two frames, each
//    with its own gap: the sides are anti-parallel to within alert / side
//    length, so a face at rest keeps both points from step to step), one a
//    vertex–side contact.
// 4. Separated polygons: the gap is the exact Euclidean distance of the
//    nearest features (vertex–side or vertex–vertex); they keep both clipped
//    points when the clipped incident side holds the nearest point, and
//    otherwise add to the nearest point the clipped ends within the alert, with
//    the reference side's normal (up to three points).
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "gouge/collide/contact_manifold.hpp"
#include "gouge/collide/wall.hpp"
#include "gouge/shape/regular_polygon.hpp"

namespace gouge {

/// The revision of the polygon contacts that this narrow phase finds, raised
/// whenever a change moves polygon trajectories (a checkpoint of another
/// revision does not continue its run): 2 from the far end of step 4.
inline constexpr int polygon_contact_revision = 2;

namespace detail {

/// Vertices and outward side normals of a regular polygon at a pose.
template <int N>
struct PolygonFrame {
    std::array<Vec2, N> v;  ///< vertices
    std::array<Vec2, N> n;  ///< outward normal of side k (from v[k] to v[k+1])
    Vec2 centre;
    double theta = 0.0, apothem = 0.0, radius = 0.0;
    PolygonFrame(const RegularPolygon<N>& s, const Pose& p)
        : centre(p.x), theta(p.theta), apothem(s.apothem()), radius(s.radius) {
        const double step = 2.0 * std::numbers::pi / N;
        const double c = std::cos(step), sn = std::sin(step);  // constants: folded at compile time
        const double ch = std::cos(0.5 * step), sh = std::sin(0.5 * step);
        Vec2 r(std::cos(p.theta), std::sin(p.theta));
        Vec2 m(ch * r.x() - sh * r.y(), sh * r.x() + ch * r.y());  // r turned by half a side
        for (int k = 0; k < N; ++k) {
            v[k] = p.x + s.radius * r;
            n[k] = m;
            r = Vec2(c * r.x() - sn * r.y(), sn * r.x() + c * r.y());
            m = Vec2(c * m.x() - sn * m.y(), sn * m.x() + c * m.y());
        }
    }
    /// Index k modulo N.
    static int wrap(int k) { return ((k % N) + N) % N; }
    /// Vertex furthest along the direction of angle a.
    [[nodiscard]] int support_at_angle(double a) const { return RegularPolygon<N>::support_at_angle(pose(), a); }
    /// Vertex furthest along u.
    [[nodiscard]] int support(const Vec2& u) const { return RegularPolygon<N>::support(pose(), u); }
    /// Side whose normal is nearest to u.
    [[nodiscard]] int side_facing(const Vec2& u) const { return RegularPolygon<N>::side_facing(pose(), u); }
    /// The pose the frame was made at.
    [[nodiscard]] Pose pose() const { return Pose{centre, theta}; }
    /// Angle of the normal of side k.
    [[nodiscard]] double normal_angle(int k) const { return theta + std::numbers::pi * (2 * k + 1) / N; }
};

/// The side of P with the largest separation from Q: (separation, side).
///
/// A side facing away from Q (n_k · (x_Q − x_P) ≤ 0) has separation at most
/// −a_P − a_Q (apothems), while the side most facing Q has at least
/// |d| cos(π/N_P) − a_P − R_Q: when |d| cos(π/N_P) > R_Q (1 − cos(π/N_Q)) the
/// sides facing away cannot hold the maximum and are skipped (the result is
/// the same; about half the work).
template <int NP, int NQ>
std::pair<double, int> max_separation(const PolygonFrame<NP>& P, const PolygonFrame<NQ>& Q) {
    double best = -INFINITY;
    int side = 0;
    const Vec2 d = Q.centre - P.centre;
    const bool facing_only =
        d.norm() * std::cos(std::numbers::pi / NP) > Q.radius * (1.0 - std::cos(std::numbers::pi / NQ)) * (1.0 + 1e-12);
    for (int k = 0; k < NP; ++k) {
        if (facing_only && P.n[k].dot(d) <= 0.0) continue;
        const int j = Q.support_at_angle(P.normal_angle(k) + std::numbers::pi);
        // the rounded support may be one off at exact ties: check its neighbours
        double s = INFINITY;
        for (int d = -1; d <= 1; ++d) s = std::min(s, P.n[k].dot(Q.v[Q.wrap(j + d)] - P.v[k]));
        if (s > best) {
            best = s;
            side = k;
        }
    }
    return {best, side};
}

/// Closest points between segment [a, b] and point p: returns the point on the segment.
inline Vec2 closest_on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
    const Vec2 ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    return a + t * ab;
}

/// The nearest pair (vertex of X, point on a side of Y) among the vertices of
/// X within ±W of ix and the sides of Y within [iy − W, iy + W): updates best,
/// on_x, on_y.
template <int NX, int NY>
void nearest_vertex_side(const PolygonFrame<NX>& X, int ix, const PolygonFrame<NY>& Y, int iy, double& best,
                         Vec2& on_x, Vec2& on_y) {
    constexpr int W = 2;  // window of features around the support vertices
    for (int a = -W; a <= W; ++a) {
        const Vec2& xv = X.v[X.wrap(ix + a)];
        for (int b = -W; b < W; ++b) {
            const Vec2 c = closest_on_segment(Y.v[Y.wrap(iy + b)], Y.v[Y.wrap(iy + b + 1)], xv);
            const double d = (c - xv).norm();
            if (d < best) {
                best = d;
                on_x = xv;
                on_y = c;
            }
        }
    }
}

/// Exact distance of separated convex polygons from the features near the
/// reference direction u (from P towards Q): returns the distance and the two
/// closest points (on P, on Q).
template <int NP, int NQ>
double exact_distance(const PolygonFrame<NP>& P, const PolygonFrame<NQ>& Q, const Vec2& u, Vec2& on_p, Vec2& on_q) {
    double best = INFINITY;
    const int ip = P.support(u), iq = Q.support(-u);
    nearest_vertex_side(P, ip, Q, iq, best, on_p, on_q);  // vertices of P against sides of Q
    nearest_vertex_side(Q, iq, P, ip, best, on_q, on_p);  // and the other way round
    return best;
}

/// The feature of a separated pair's nearest point when it is not a clipped end
/// (the clipped ends are features 0 and 1 in their order along the reference
/// side, whatever the manifold: an end keeps its warm start as the pair turns
/// from corner to side).
inline constexpr std::uint32_t nearest_feature = 2;

/// Contact frames with P the reference polygon (side k, separation s) and Q
/// incident; `flip` when P is body j. Normals point from j to i.
template <int NP, int NQ>
void clip_and_emit(const PolygonFrame<NP>& P, const PolygonFrame<NQ>& Q, int k, double s, bool flip, double alert,
                   ContactManifold& out) {
    const Vec2 nref = P.n[k];
    const Vec2 p1 = P.v[k], p2 = P.v[P.wrap(k + 1)];
    const int m = Q.side_facing(-nref);
    Vec2 q[2] = {Q.v[m], Q.v[Q.wrap(m + 1)]};
    // clip the incident side to the reference side's extent along u
    const Vec2 u = (p2 - p1).normalized();
    const double lo = u.dot(p1), hi = u.dot(p2);
    double t0 = u.dot(q[0]), t1 = u.dot(q[1]);
    int kept = 0;
    Vec2 pts[2];
    if (std::abs(t1 - t0) > 0.0) {
        const double a = std::max(std::min(t0, t1), lo), b = std::min(std::max(t0, t1), hi);
        if (a <= b) {
            auto at = [&](double t) { return q[0] + (t - t0) / (t1 - t0) * (q[1] - q[0]); };
            pts[0] = at(a);
            pts[1] = at(b);
            kept = (b - a) > 1e-12 * (hi - lo) ? 2 : 1;
        }
    } else if (t0 >= lo && t0 <= hi) {
        pts[0] = q[0];
        kept = 1;
    }
    double g[2] = {INFINITY, INFINITY};
    int count = 0;
    Vec2 keep[2];
    std::uint32_t end[2] = {0, 1};  // which clipped end, along the reference side: the point's feature
    for (int c = 0; c < kept; ++c) {
        const double gc = nref.dot(pts[c] - p1);
        if (gc < alert) {
            keep[count] = pts[c];
            end[count] = static_cast<std::uint32_t>(c);
            g[count++] = gc;
        }
    }
    const Vec2 n = flip ? nref : Vec2(-nref);  // from j to i
    const Vec2& xi = flip ? Q.centre : P.centre;
    const Vec2& xj = flip ? P.centre : Q.centre;
    auto emit = [&](const Vec2& c, double gap, std::uint32_t feature, const Vec2& normal) {
        ContactFrame f;
        f.feature = feature;
        f.normal = normal;
        f.gap = gap;
        f.lever_i = c - xi;
        f.lever_j = c - xj;
        f.branch = xi - xj;
        f.rolling_arm = f.branch.norm();
        out.push(f);
    };
    if (s > 0.0) {  // separated: the gap is the exact distance of the nearest features
        Vec2 on_p, on_q;
        const double d = exact_distance(P, Q, nref, on_p, on_q);
        if (d >= alert) return;
        if (count == 2 && std::min(g[0], g[1]) <= d * (1.0 + 1e-9) + 1e-15) {  // facing sides
            for (int c = 0; c < 2; ++c) emit(keep[c] - 0.5 * g[c] * nref, g[c], end[c], n);
            return;
        }
        const Vec2 dir = d > 0.0 ? Vec2((on_q - on_p) / d) : nref;
        emit(0.5 * (on_p + on_q), d, nearest_feature, flip ? dir : Vec2(-dir));
        // and every clipped end of the incident side that is within the alert and not
        // the nearest point, nearest the reference line first, with the reference side's
        // normal. In random draws all such pairs but one in 597 have vertex–vertex nearest
        // features, whose normal (corner to corner, a median 2.5–8.2° and at most 22° from
        // the reference normal) turns as one corner slides past the other onto the
        // reference side: the end beside the nearest point (at most 0.019 of the
        // circumscribed diameter away) holds the line that corner then meets. The far end
        // is where a grain rocking on that corner lands: without it a pair of squares
        // turning 0.11 rad a step against each other closed 0.035 d within one step
        // (docs/performance.md, "Contacts that close within a step").
        int order[2] = {0, 1};
        if (count == 2 && g[1] < g[0]) std::swap(order[0], order[1]);
        for (int o = 0; o < count; ++o) {
            const int c = order[o];
            if ((keep[c] - on_q).norm() > 1e-9 * (P.radius + Q.radius))
                emit(keep[c] - 0.5 * g[c] * nref, g[c], end[c], n);
        }
        return;
    }
    if (count == 2) {  // side–side: the ends of the common segment
        for (int c = 0; c < 2; ++c) emit(keep[c] - 0.5 * g[c] * nref, g[c], end[c], n);
        return;
    }
    if (count == 1) {
        emit(keep[0] - 0.5 * g[0] * nref, g[0], end[0], n);
        return;
    }
    // overlapping but the incident side lies outside the reference side's
    // extent (corner against corner): the deepest incident vertex
    const int j = Q.support(-nref);
    const double gj = nref.dot(Q.v[j] - p1);
    emit(Q.v[j] - 0.5 * gj * nref, gj, 0, n);
}

}  // namespace detail

/// Frames of polygon a (at pa) and polygon b (at pb, the minimum image of b
/// relative to a) closer than `alert`: 0, 1 (vertex–side), 2 (side–side) or, for a
/// separated pair whose nearest point is a corner, up to 3 (step 4 above).
template <int NA, int NB>
void collide(const RegularPolygon<NA>& a, const Pose& pa, const RegularPolygon<NB>& b, const Pose& pb, double alert,
             ContactManifold& out) {
    const detail::PolygonFrame<NA> A(a, pa);
    const detail::PolygonFrame<NB> B(b, pb);
    const auto [sa, ka] = detail::max_separation(A, B);
    if (sa >= alert) return;
    const auto [sb, kb] = detail::max_separation(B, A);
    if (sb >= alert) return;
    // reference side: the larger separation; a relative margin favours A, so
    // that parallel faces do not swap roles from one step to the next
    const double margin = 1e-9 * (a.radius + b.radius);
    if (sb > sa + margin)
        detail::clip_and_emit(B, A, kb, sb, true, alert, out);
    else
        detail::clip_and_emit(A, B, ka, sa, false, alert, out);
}

/// Frames of polygon a at pa against wall w: the vertices of the side facing
/// the wall that are closer than `alert` (two when a side rests on it).
template <int N>
void collide(const RegularPolygon<N>& a, const Pose& pa, const HorizontalWall& w, double alert, ContactManifold& out) {
    const Vec2 n(0.0, w.facing);  // from the wall to the particle
    const int k = RegularPolygon<N>::side_facing(pa, -n);
    for (int c = 0; c < 2; ++c) {
        const Vec2 v = a.vertex(pa, k + c);
        const double gap = w.facing * (v.y() - w.y);
        if (gap >= alert) continue;
        ContactFrame f;
        f.feature = static_cast<std::uint32_t>(c);
        f.normal = n;
        f.gap = gap;
        const Vec2 point = v - 0.5 * gap * n;
        f.lever_i = point - pa.x;
        f.lever_j = Vec2(0.0, 0.0);
        f.branch = -f.lever_i;
        f.rolling_arm = 2.0 * std::abs(pa.x.y() - w.y);  // to the mirror image
        out.push(f);
    }
}

}  // namespace gouge
