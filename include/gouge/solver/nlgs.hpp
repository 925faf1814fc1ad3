#pragma once
// Nonlinear Gauss–Seidel over contact groups (Jean 1999; Radjai & Richefeu,
// Mech. Mater. 41, 715, 2009). Each contact in turn: its free local velocity
// b = U − W R from the current body velocities, the law's exact local solve,
// and the change of its impulse pushed into the two bodies' velocities: O(1)
// per contact, no global matrix. Sweeps alternate forward and backward
// (symmetric Gauss–Seidel: deterministic, and it damps the directional bias
// of a one-way sweep).
//
// Convergence (docs/method.md, "Time stepping", after LMGC90's "Quad" and "Maxm" norms): over
// one iteration, ΔU_α = W_α ΔR_α is the jump of contact α's local velocity
// caused by its own update, and WR_α = W_α R_α the velocity its impulse produces;
//   quad = sqrt(Σ|ΔU|² / Σ|WR|²),  maxm = max|ΔU| / sqrt(Σ|WR|² / n).
// The NLGS stops when quad < tol and maxm < 16 tol, or at the iteration cap.
// With NlgsSettings::normal_jump = v > 0 it also needs max_α ΔU_n,α < v: no
// contact's own update raised its normal velocity by v or more, i.e. none was
// left approaching faster than v beyond its law by the other contacts'
// updates, so that no single contact drifts into an overlap by h v or more in
// a step while the norms over all contacts are met (an absolute test per
// contact; the shear cell's ShearCellSettings::overlap_per_step sets v = ε d / h).
// With NlgsSettings::check_every = k > 2 (LMGC90 tests convergence once per
// block of gs_it1 iterations too) the norms are summed and the test made only
// on the last two sweeps of every k (one forward, one backward), on a full
// sweep that skipping asks for, and on the last sweep the cap allows: the
// other sweeps skip the norms' arithmetic (about a tenth of an update's
// cost). Without skipping the norms feed nothing back, so the sweeps are
// those of k = 1 and the solve stops on the first tested sweep that meets the
// tolerance, at or after the sweep where k = 1 stops (the norms are not
// monotone: not always within k sweeps of it). With skipping, the full sweep
// that a met tolerance asks for comes only after a tested sweep, so the
// sweeps part from k = 1's there.
//
// Relaxation (NlgsSettings::relaxation ω ≠ 1; block successive
// over-relaxation, the `relax` argument of LMGC90's NLGS): the exact
// local solution R_GS is relaxed to Π_K(R_old + ω (R_GS − R_old)), the
// projection onto the contact's cone keeping every iterate admissible (also
// for ω < 1: R_old may lie outside the cone, after an NNCG extrapolation or a
// warm start into a cone that shrank); laws without a projection (RoughWall)
// keep ω = 1.
//
// Skipping open contacts (NlgsSettings::skip_open = S > 0; the idea is that
// of LMGC90's NLGS, the schedule gouge's own): every skip_interval (4) sweeps,
// and on the sweeps just before and after a full one, a row list chooses its
// active rows again; at each such rebuild a contact whose impulse is zero
// after its updates (open) starts to sit out the next 1, 2, 4, … rebuilds, at
// most S / 4 rounded up (S = 64: 16 rebuilds, about 64 sweeps); a contact
// with a nonzero impulse is active. A sweep that
// meets the tolerance while some contact sat out is not the last: the next
// sweep updates every contact and must meet the tolerance itself, so a solve
// stops only on a sweep of every contact, and the stopping test means what it
// means without skipping. The runs live in the rows, rebuilt every step, and
// advance the same way on any thread count.
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <type_traits>
#include <cstddef>
#include <optional>
#include <span>
#include <tuple>
#include <utility>
#include <vector>

#include "gouge/solver/contact_group.hpp"
#include "gouge/solver/step_settings.hpp"

namespace gouge {

/// Outcome of one NLGS solve.
struct NlgsResult {
    int iterations = 0;       ///< sweeps made
    bool converged = false;   ///< tolerance reached before the cap
    double quad = 0.0;        ///< last quad norm
    double maxm = 0.0;        ///< last maxm norm
    double max_normal_jump = 0.0;  ///< last tested sweep's max(ΔU_n, 0) over the contacts (NlgsSettings::normal_jump)
    std::size_t updates = 0;  ///< local solves made (contacts × iterations, less the skipped)
    std::size_t skipped = 0;  ///< local solves not made: open contacts sitting out (NlgsSettings::skip_open)
    std::size_t last_sweep_skipped = 0;  ///< of which in the last sweep (0 whenever converged)
};

namespace detail {

/// Running sums of one iteration's convergence norms.
struct NormSums {
    bool measured = true;  ///< whether this sweep sums the norms at all (NlgsSettings::check_every)
    double dU2 = 0.0, WR2 = 0.0, max_dU2 = 0.0;
    double max_dUn = 0.0;     ///< max(ΔU_n, 0): the largest rise of a contact's normal velocity at its own update
    std::size_t count = 0;    ///< rows of the sweep, skipped or not
    std::size_t skipped = 0;  ///< of which sat out (open, NlgsSettings::skip_open)

    /// Adds another block's sums (in block order, so that totals do not depend on the thread count).
    void add(const NormSums& o) {
        dU2 += o.dU2;
        WR2 += o.WR2;
        max_dU2 = std::max(max_dU2, o.max_dU2);
        max_dUn = std::max(max_dUn, o.max_dUn);
        count += o.count;
        skipped += o.skipped;
    }
};

/// Local velocity (ũ_n, u_t[, w]) of row r from the current body velocities.
template <int D, class P>
inline LocalVector<D> current_local_velocity(const ContactRow<D, P>& r, const BodyMotion& a, const BodyMotion& b) {
    const double dvx = a.vx - b.vx, dvy = a.vy - b.vy;
    LocalVector<D> U;
    U[0] = r.nx * dvx + r.ny * dvy + r.cross_n_i * a.w - r.cross_n_j * b.w + r.bias;
    U[1] = -r.ny * dvx + r.nx * dvy + r.cross_t_i * a.w - r.cross_t_j * b.w;
    if constexpr (D == 3) U[2] = a.w - b.w;
    return U;
}

/// Adds the local impulse dR of row r to its bodies' velocities.
template <int D, class P>
inline void apply_impulse(const ContactRow<D, P>& r, const std::type_identity_t<LocalVector<D>>& dR, BodyMotion& a, BodyMotion& b) {
    const double px = r.nx * dR[0] - r.ny * dR[1];
    const double py = r.ny * dR[0] + r.nx * dR[1];
    double ti = r.cross_n_i * dR[0] + r.cross_t_i * dR[1];
    double tj = r.cross_n_j * dR[0] + r.cross_t_j * dR[1];
    if constexpr (D == 3) {
        ti += dR[2];
        tj += dR[2];
    }
    a.vx += a.inv_mass_x * px;
    a.vy += a.inv_mass_y * py;
    a.w += a.inv_inertia * ti;
    b.vx -= b.inv_mass_x * px;
    b.vy -= b.inv_mass_y * py;
    b.w -= b.inv_inertia * tj;
}

/// The local problem U = b + W R of row r at the current velocities (its
/// law's parameters are the row's own, r.law).
template <int D, class P>
inline LocalProblem<D> local_problem(const ContactRow<D, P>& r, const BodyMotion& a, const BodyMotion& b) {
    LocalProblem<D> p;
    p.W = r.W;
    const LocalVector<D> U = current_local_velocity(r, a, b);
    for (int q = 0; q < D; ++q) {
        double s = U[q];
        for (int c = 0; c < D; ++c) s -= r.W[q * D + c] * r.R[c];
        p.b[q] = s;
    }
    return p;
}

/// The plain update (ω = 1): a type of its own, so that the sweep's inner
/// loop carries no relaxation code at all.
struct NoRelaxation {};
/// A relaxed update with ω ≠ 1.
struct Relaxation {
    double omega;
};
/// NoRelaxation or Relaxation.
template <class X>
concept RelaxationPolicy = std::same_as<X, NoRelaxation> || std::same_as<X, Relaxation>;

/// f(NoRelaxation{}) when omega is 1, else f(Relaxation{omega}).
template <class F>
inline decltype(auto) with_relaxation(double omega, F&& f) {
    if (omega == 1.0) return f(NoRelaxation{});
    return f(Relaxation{omega});
}

/// A law whose cone has a projection (law/coulomb.hpp, law/rolling_friction.hpp).
template <class L>
concept ProjectingLaw = requires(const LocalVector<L::dofs>& R, const typename L::Parameters& k) {
    { L::project(R, k) } -> std::same_as<LocalVector<L::dofs>>;
};

/// The exact local solve of one contact at the velocities of bodies a and b
/// (b as row r sees it), relaxed by `relax`, its share of the norms;
/// stores the new impulse in r and returns its change. The norms measure the
/// exact solve's step R_GS − R_old, whatever ω: relaxation scales the
/// step taken, not the residual the stopping test reads.
template <ContactLaw L, RelaxationPolicy X>
[[gnu::always_inline]] inline LocalVector<L::dofs> local_update(RowOf<L>& r, const BodyMotion& a,
                                                                const BodyMotion& b, NormSums& sums,
                                                                const X& relax) {
    constexpr int D = L::dofs;
    const LocalProblem<D> p = local_problem(r, a, b);
    LocalVector<D> R = L::solve(p, r.law);
    LocalVector<D> dR;
    for (int q = 0; q < D; ++q) dR[q] = R[q] - r.R[q];
    if (sums.measured) {  // the same for a whole sweep: a branch the predictor gets right
        double dU2 = 0.0, WR2 = 0.0;
        for (int q = 0; q < D; ++q) {
            double wr = 0.0, wdr = 0.0;
            for (int c = 0; c < D; ++c) {
                wr += r.W[q * D + c] * R[c];
                wdr += r.W[q * D + c] * dR[c];
            }
            dU2 += wdr * wdr;  // the jump of U the exact update causes
            WR2 += wr * wr;    // the velocity its impulse produces
            if (q == 0) sums.max_dUn = std::max(sums.max_dUn, wdr);  // > 0: it was approaching, beyond its law
        }
        sums.dU2 += dU2;
        sums.WR2 += WR2;
        sums.max_dU2 = std::max(sums.max_dU2, dU2);
    }
    if constexpr (std::same_as<X, Relaxation> && ProjectingLaw<L>) {
        for (int q = 0; q < D; ++q) R[q] = r.R[q] + relax.omega * dR[q];
        R = L::project(R, r.law);
        for (int q = 0; q < D; ++q) dR[q] = R[q] - r.R[q];
    }
    r.R = R;
    return dR;
}

/// The exact local solve of one contact at the current velocities, its
/// impulse change pushed into the two bodies, and its share of the norms.
template <ContactLaw L, RelaxationPolicy X>
[[gnu::always_inline]] inline void update_contact(RowOf<L>& r, std::span<BodyMotion> motion, NormSums& sums,
                                                   const X& relax) {
    BodyMotion& a = motion[r.i];
    BodyMotion& b = motion[r.j];
    const LocalVector<L::dofs> dR = local_update<L>(r, a, b, sums, relax);
    apply_impulse(r, dR, a, b);
}

/// Every contact updated on every sweep (skip_open = 0): a type of its
/// own, so that the plain sweep carries no skipping code.
struct NoSkipping {};

/// Sweeps between two rebuilds of a row list's active rows under skipping.
inline constexpr int skip_interval = 4;

/// Open contacts sit out runs of whole intervals of skip_interval sweeps. On
/// a `rebuild` sweep the row list's active rows are chosen again (into
/// `*active`, kept by the caller for that row list): a row whose impulse is
/// nonzero is active; an open row that was active sits out the next 1, 2, 4,
/// … intervals, at most `longest`; `initial` (the solve's first sweep) makes
/// every row active without starting a run (no row has been solved yet);
/// `full` makes every row active for this sweep. The runs live in the rows.
struct Skipping {
    std::uint16_t longest;  ///< in intervals
    bool rebuild, initial, full;
    std::vector<std::uint32_t>* active;
};
/// NoSkipping or Skipping.
template <class Y>
concept SkippingPolicy = std::same_as<Y, NoSkipping> || std::same_as<Y, Skipping>;

/// The state of a skipping solve from one sweep to the next (the same on every thread).
struct SkipClock {
    int sweep = 0;      ///< sweeps made
    bool full = false;  ///< this sweep updates every row (the previous one met the tolerance with rows out)
    bool after_full = false;
    /// The policy of this sweep for the row list whose active rows are `active`.
    [[nodiscard]] Skipping policy(int skip_open, std::vector<std::uint32_t>& active) const {
        const int intervals = std::max(1, (skip_open + skip_interval - 1) / skip_interval);
        return Skipping{static_cast<std::uint16_t>(intervals), sweep % skip_interval == 0 || full || after_full,
                        sweep == 0, full, &active};
    }
    /// Whether the coming sweep sums the norms and tests the tolerance (NlgsSettings::check_every = k):
    /// the last two sweeps of every k (one forward, one backward: the two directions' norms
    /// differ, and a test of one direction alone can stop far later), a full sweep, and the
    /// last one the cap allows. k = 1 and 2 test every sweep.
    [[nodiscard]] bool measures(const NlgsSettings& s) const {
        const int k = s.check_every, place = (sweep + 1) % k;  // 0 on a block's last sweep
        return k <= 2 || place == 0 || place == k - 1 || full || sweep + 1 == s.max_iterations;
    }
    /// After a sweep: whether it ends the solve, given that its norms met the tolerance (`met`).
    bool advance(bool met, std::size_t skipped) {
        ++sweep;
        after_full = full;
        full = met && skipped > 0;  // met with rows out: one more sweep, of every row
        return met && skipped == 0;
    }
};

/// f(x, y) with x the relaxation policy of ω and y NoSkipping (skip_open = 0)
/// or `skipping()`, the Skipping policy of the row list at hand.
template <class F, class P>
inline decltype(auto) with_policies(const NlgsSettings& s, P&& skipping, F&& f) {
    return with_relaxation(s.relaxation, [&](const auto& relax) -> decltype(auto) {
        if (s.skip_open == 0) return f(relax, NoSkipping{});
        return f(relax, skipping());
    });
}

/// Chooses the active rows of a row list for the interval that starts (see Skipping).
template <int D, class P>
inline void rebuild_active(std::vector<ContactRow<D, P>>& rows, const Skipping& skip) {
    std::vector<std::uint32_t>& active = *skip.active;
    active.resize(rows.size());
    std::size_t m = 0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
        ContactRow<D, P>& r = rows[k];
        bool open = true;
        for (double x : r.R) open = open && x == 0.0;
        if (!open || skip.initial) {  // loaded (or closed during a full sweep), or a new solve: active
            r.skip_period = r.skip_left = 0;
        } else if (r.skip_left == 0) {  // open after an interval of updates: a run of twice the last
            r.skip_period = static_cast<std::uint16_t>(
                std::min<unsigned>(skip.longest, r.skip_period == 0 ? 1u : 2u * r.skip_period));
            r.skip_left = r.skip_period;
        } else {
            --r.skip_left;
        }
        active[m] = static_cast<std::uint32_t>(k);
        m += (r.skip_left == 0 || skip.full) ? 1 : 0;  // branch-free: the list is rebuilt often
    }
    active.resize(m);
}

/// One Gauss–Seidel sweep over contact rows of law L, forward or backward,
/// relaxed by `relax`, open contacts skipped by `skip`.
///
/// With skipping, the rows sweep through their list of active rows, chosen
/// every skip_interval sweeps: a test per row on whether it sits out costs a
/// branch misprediction about as dear as the update it saves.
template <ContactLaw L, RelaxationPolicy X, SkippingPolicy Y = NoSkipping>
inline void sweep_rows(std::vector<RowOf<L>>& rows, std::span<BodyMotion> motion, bool forward,
                       NormSums& sums, const X& relax, const Y& skip = {}) {
    const std::size_t n = rows.size();
    if constexpr (std::same_as<Y, NoSkipping>) {
        for (std::size_t k = 0; k < n; ++k) update_contact<L>(rows[forward ? k : n - 1 - k], motion, sums, relax);
    } else {
        if (skip.rebuild) rebuild_active(rows, skip);
        const std::vector<std::uint32_t>& active = *skip.active;
        const std::size_t m = active.size();
        for (std::size_t q = 0; q < m; ++q) update_contact<L>(rows[active[forward ? q : m - 1 - q]], motion, sums, relax);
        sums.skipped += n - m;
    }
    sums.count += n;
}

/// One Gauss–Seidel sweep over a group, forward or backward.
template <ContactLaw L, RelaxationPolicy X, SkippingPolicy Y = NoSkipping>
inline void sweep(ContactGroup<L>& g, std::span<BodyMotion> motion, bool forward, NormSums& sums, const X& relax,
                  const Y& skip = {}) {
    sweep_rows<L>(g.rows, motion, forward, sums, relax, skip);
}

/// quad and maxm of one iteration's sums into `res`; whether they meet the tolerance.
inline bool converged_norms(const NormSums& sums, NlgsResult& res, const NlgsSettings& s) {
    if (sums.WR2 > 0.0) {
        res.quad = std::sqrt(sums.dU2 / sums.WR2);
        res.maxm = std::sqrt(sums.max_dU2 / (sums.WR2 / static_cast<double>(sums.count)));
    } else {  // no impulse anywhere: converged iff nothing changed
        res.quad = res.maxm = sums.dU2 > 0.0 ? INFINITY : 0.0;
    }
    res.max_normal_jump = sums.max_dUn;
    return res.quad < s.tolerance && res.maxm < 16.0 * s.tolerance &&
           (s.normal_jump <= 0.0 || sums.max_dUn < s.normal_jump);
}

}  // namespace detail

/// Applies every contact's current impulse to the body velocities (warm start).
template <ContactLaw L>
void apply_impulses(const ContactGroup<L>& g, std::span<BodyMotion> motion) {
    for (const auto& r : g.rows) detail::apply_impulse(r, r.R, motion[r.i], motion[r.j]);
}

namespace detail {
/// A group's rows (ImageContacts brings its own overload, found by ADL).
template <ContactLaw L>
std::vector<RowOf<L>>& rows_of(ContactGroup<L>& g) {
    return g.rows;
}
/// Pushes the impulse change dR of one of a group's rows into its bodies.
template <ContactLaw L>
void push_impulse(const ContactGroup<L>& /*g*/, const RowOf<L>& r, const LocalVector<L::dofs>& dR,
                  std::span<BodyMotion> motion) {
    apply_impulse(r, dR, motion[r.i], motion[r.j]);
}

/// The nonsmooth nonlinear conjugate gradient (NNCG) of Silcowitz, Niebe &
/// Erleben (2010) around the Gauss–Seidel map x ↦ GS(x): with the step
/// d_k = GS(x_k) − x_k, β_k = |d_k|² / |d_{k−1}|² (restart, β = 0, when
/// β > 1), the iterate x_{k+1} = GS(x_k) + β_k p_{k−1} and the direction
/// p_k = d_k + β_k p_{k−1}. The extrapolated impulses may leave the cones for
/// a moment: the next sweep's exact local solves bring each contact back, and
/// the solve ends on a sweep.
template <class... G>
class ConjugateGradient {
public:
    explicit ConjugateGradient(G&... groups) { init(std::index_sequence_for<G...>{}, groups...); }
    /// After a sweep: the step's norm, β, and the extrapolation applied to
    /// the impulses and the body velocities.
    void extrapolate(std::span<BodyMotion> motion, G&... groups) {
        extrapolate(std::index_sequence_for<G...>{}, motion, groups...);
    }

private:
    template <std::size_t... I>
    void init(std::index_sequence<I...>, G&... groups) {
        (std::get<I>(state_).resize(rows_of(groups)), ...);
    }
    template <std::size_t... I>
    void extrapolate(std::index_sequence<I...>, std::span<BodyMotion> motion, G&... groups) {
        double d2 = 0.0;
        (std::get<I>(state_).add_step(rows_of(groups), d2), ...);
        double beta = previous_d2_ > 0.0 ? d2 / previous_d2_ : 0.0;
        if (beta > 1.0) beta = 0.0;  // restart
        (std::get<I>(state_).advance(groups, rows_of(groups), beta, motion), ...);
        previous_d2_ = d2;
    }
    template <class Group>
    struct State {
        using Row = std::remove_cvref_t<decltype(rows_of(std::declval<Group&>())[0])>;
        using Vec = decltype(Row::R);
        std::vector<Vec> previous, direction;
        void resize(const std::vector<Row>& rows) {
            previous.resize(rows.size());
            direction.assign(rows.size(), Vec{});
            for (std::size_t k = 0; k < rows.size(); ++k) previous[k] = rows[k].R;
        }
        void add_step(const std::vector<Row>& rows, double& d2) const {
            for (std::size_t k = 0; k < rows.size(); ++k)
                for (std::size_t q = 0; q < rows[k].R.size(); ++q) {
                    const double d = rows[k].R[q] - previous[k][q];
                    d2 += d * d;
                }
        }
        void advance(const Group& g, std::vector<Row>& rows, double beta, std::span<BodyMotion> motion) {
            for (std::size_t k = 0; k < rows.size(); ++k) {
                Vec& R = rows[k].R;
                Vec dR{};
                for (std::size_t q = 0; q < R.size(); ++q) {
                    const double d = R[q] - previous[k][q];
                    dR[q] = beta * direction[k][q];
                    direction[k][q] = d + dR[q];
                    R[q] += dR[q];
                }
                if (beta > 0.0) push_impulse(g, rows[k], dR, motion);
                previous[k] = R;
            }
        }
    };
    std::tuple<State<G>...> state_;
    double previous_d2_ = 0.0;
};
}  // namespace detail

/// NLGS over all the given groups (ContactGroup, or ImageContacts of a
/// Lees–Edwards cell) until converged or capped; with
/// `s.conjugate_gradient`, each sweep is followed by the NNCG extrapolation
/// (detail::ConjugateGradient), no contact is skipped (s.skip_open is
/// ignored) and every sweep is tested (s.check_every is ignored). A solve whose last allowed sweep met the tolerance with contacts
/// sitting out reports converged = false: it did not end on a full sweep.
template <class... G>
NlgsResult nlgs(std::span<BodyMotion> motion, const NlgsSettings& s, G&... groups) {
    NlgsResult res;
    const std::size_t contacts = (groups.size() + ... + std::size_t{0});
    if (contacts == 0) {
        res.converged = true;
        return res;
    }
    std::optional<detail::ConjugateGradient<G...>> cg;
    if (s.conjugate_gradient) cg.emplace(groups...);
    NlgsSettings sweeping = s;
    if (s.conjugate_gradient) {
        sweeping.skip_open = 0;    // NNCG extrapolates every row: no skipping
        sweeping.check_every = 1;  // and its norms jump with the extrapolations: tested on every sweep
    }
    detail::SkipClock clock;
    std::array<std::vector<std::uint32_t>, sizeof...(G)> active;  // each group's active rows under skipping
    for (int it = 0; it < s.max_iterations; ++it) {
        detail::NormSums sums;
        sums.measured = clock.measures(sweeping);
        const bool forward = (it % 2) == 0;
        auto sweep_all = [&]<std::size_t... I>(std::index_sequence<I...>) {
            auto one = [&](auto& g, std::vector<std::uint32_t>& list) {
                detail::with_policies(sweeping, [&] { return clock.policy(s.skip_open, list); },
                                      [&](const auto& relax, const auto& skip) {
                                          using detail::sweep;  // other group types bring theirs (ADL)
                                          sweep(g, motion, forward, sums, relax, skip);
                                      });
            };
            if (forward) {
                (one(groups, active[I]), ...);
            } else {  // a true backward sweep: the groups in reverse order too
                constexpr std::size_t n = sizeof...(G);
                auto tied = std::forward_as_tuple(groups...);
                ((one(std::get<n - 1 - I>(tied), active[n - 1 - I])), ...);
            }
        };
        sweep_all(std::index_sequence_for<G...>{});
        res.iterations = it + 1;
        res.updates += contacts - sums.skipped;
        res.skipped += sums.skipped;
        res.last_sweep_skipped = sums.skipped;
        const bool met = sums.measured && detail::converged_norms(sums, res, s);
        if (clock.advance(met, sums.skipped)) {
            res.converged = true;
            break;
        }
        if (cg && it + 1 < s.max_iterations) cg->extrapolate(motion, groups...);  // not after the last sweep
    }
    return res;
}

namespace detail {
// Σ |R − Π_K(R − ρ Ũ)|² and Σ |R|² of a group's contacts.
template <ContactLaw L>
void add_natural_map_terms(std::span<const BodyMotion> motion, const ContactGroup<L>& g, double& err2, double& norm2) {
    for (const auto& r : g.rows) {
        const auto p = local_problem(r, motion[r.i], motion[r.j]);
        err2 += L::natural_map_residual(p, r.law, r.R, 1.0 / r.W[0]);
        for (double x : r.R) norm2 += x * x;
    }
}
}  // namespace detail

/// Natural-map error of the global problem at the current velocities and
/// impulses (docs/method.md, "Time stepping"): sqrt(Σ_α |R_α − Π_K(R_α − ρ_α Ũ_α)|²) / |R|,
/// with ρ_α = 1/W_nn,α so that every term is an impulse; 0 for an exact
/// solution of every contact's law.
template <class... G>
double natural_map_error(std::span<const BodyMotion> motion, const G&... groups) {
    double err2 = 0.0, norm2 = 0.0;
    using detail::add_natural_map_terms;  // other group types bring theirs (argument-dependent lookup)
    (add_natural_map_terms(motion, groups, err2, norm2), ...);
    return norm2 > 0.0 ? std::sqrt(err2 / norm2) : std::sqrt(err2);
}

}  // namespace gouge
