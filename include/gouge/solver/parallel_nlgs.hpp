#pragma once
// A parallel NLGS that keeps Gauss–Seidel's convergence and is deterministic
// for a given thread count. The periodic cell is cut into 2T vertical strips
// of equal width (T threads, thread t owning strips 2t and 2t+1); a contact
// whose two particles lie in one strip is that strip's, one whose particles
// lie in neighbouring strips s and s+1 belongs to the boundary s|s+1. One
// sweep is
//   phase 0: thread t sweeps strip 2t, the boundary 2t|2t+1, strip 2t+1:
//            only bodies of its own strips;
//   phase 1: thread t sweeps the boundary 2t+1|2t+2 (the one it shares with
//            thread t+1); these boundaries touch disjoint bodies;
//   phase 2: the contacts of free wall k, by thread k mod T (each wall is
//            one body; a particle touching two walls sends them to serial);
//            a fixed wall (all inverse masses 0, never written) is copied
//            for each thread and its contacts swept in phase 0 with their
//            particle's strip;
//   serial:  anything left (a contact spanning more than two strips), by
//            thread 0;
// each phase a true Gauss–Seidel sweep over its contacts (no two threads ever
// write one body's velocity), the phases separated by barriers. Backward
// sweeps run the phases and every list in reverse. The norms are summed per
// thread and combined in thread order, so the result depends on T (the
// partition) but not on timing. This is domain decomposition of the
// Gauss–Seidel sweep (Renouf, Dubois & Alart, J. Comput. Appl. Math. 168,
// 2004, discuss such parallel NSCD sweeps).
#include <atomic>
#include <cmath>
#include <functional>
#include <thread>
#include <tuple>
#include <type_traits>
#include <vector>

#include "gouge/core/error.hpp"
#include "gouge/core/periodic_box.hpp"
#include "gouge/solver/nlgs.hpp"

namespace gouge {

/// A pool of T − 1 worker threads plus the caller, running one function on
/// all T at once; workers spin briefly, then sleep, between jobs.
class ThreadTeam {
public:
    explicit ThreadTeam(int threads) : threads_(threads) {
        require(threads >= 1 && threads <= 256, "threads: need 1 to 256");
        for (int t = 1; t < threads_; ++t) workers_.emplace_back([this, t] { work(t); });
    }
    ThreadTeam(const ThreadTeam&) = delete;
    ThreadTeam& operator=(const ThreadTeam&) = delete;
    ~ThreadTeam() {
        stop_ = true;
        job_.fetch_add(1, std::memory_order_release);
        job_.notify_all();
        for (auto& w : workers_) w.join();
    }
    [[nodiscard]] int size() const { return threads_; }

    /// Runs f(t) for t = 0..T−1 (t = 0 on the calling thread); returns when all are done.
    void run(const std::function<void(int)>& f) {
        if (threads_ == 1) {
            f(0);
            return;
        }
        f_ = &f;
        done_.store(0, std::memory_order_relaxed);
        job_.fetch_add(1, std::memory_order_release);
        job_.notify_all();
        f(0);
        wait_until([&] { return done_.load(std::memory_order_acquire) == threads_ - 1; });
    }

    /// Waits until all T threads of the current job have arrived.
    void barrier() {
        if (threads_ == 1) return;
        const unsigned gen = generation_.load(std::memory_order_acquire);
        if (arrived_.fetch_add(1, std::memory_order_acq_rel) == threads_ - 1) {
            arrived_.store(0, std::memory_order_relaxed);
            generation_.fetch_add(1, std::memory_order_release);
        } else {
            wait_until([&] { return generation_.load(std::memory_order_acquire) != gen; });
        }
    }

private:
    template <class Ready>
    static void wait_until(Ready ready) {
        for (int spin = 0; !ready(); ++spin)
            if (spin > 2000) std::this_thread::yield();
    }
    void work(int t) {
        unsigned seen = 0;
        for (;;) {
            // spin a little for the next job, then sleep on the counter
            for (int spin = 0; job_.load(std::memory_order_acquire) == seen && spin < 20000; ++spin) {
            }
            job_.wait(seen, std::memory_order_acquire);
            seen = job_.load(std::memory_order_acquire);
            if (stop_) return;
            (*f_)(t);
            done_.fetch_add(1, std::memory_order_acq_rel);
        }
    }
    int threads_;
    std::vector<std::thread> workers_;
    const std::function<void(int)>* f_ = nullptr;
    std::atomic<unsigned> job_{0};
    std::atomic<int> done_{0}, arrived_{0};
    std::atomic<unsigned> generation_{0};
    std::atomic<bool> stop_{false};
};

/// Which contacts each thread sweeps in each phase.
struct StripSchedule {
    int threads = 1;
    bool usable = false;  ///< false: the cell is too narrow for 2T strips (run serially)
    // [phase][thread] -> contact indices of each group (groups in order)
    std::vector<std::vector<std::vector<std::vector<std::uint32_t>>>> lists;
    std::vector<std::vector<std::uint32_t>> serial;  ///< [group] -> indices swept by thread 0 after the phases
    std::vector<int> body_strip;  ///< strip of each particle (walls: none)
    std::vector<bool> fixed;      ///< [body] whether a wall is fixed (copied per thread)
};

namespace detail {

/// f(g, index) for each group, last first.
template <std::size_t I = 0, class F, class G, class... Gs>
inline void reverse_each(F& f, G& g, Gs&... rest) {
    if constexpr (sizeof...(Gs) > 0) reverse_each<I + 1>(f, rest...);
    f(g, std::integral_constant<std::size_t, I>{});
}

/// f(g, index) for each group, first first.
template <std::size_t I = 0, class F, class G, class... Gs>
inline void forward_each(F& f, G& g, Gs&... rest) {
    f(g, std::integral_constant<std::size_t, I>{});
    if constexpr (sizeof...(Gs) > 0) forward_each<I + 1>(f, rest...);
}

/// Bodies per cache line and more: the padding between two strips' blocks of
/// the gathered velocities, so that no two threads ever write one line.
inline constexpr std::size_t strip_padding = 2;

}  // namespace detail

/// The schedule for T threads of the given groups, from the particles' x
/// (particles are bodies 0..N−1; walls follow) in a cell of period L.
template <ContactLaw... L>
StripSchedule strip_schedule(int threads, std::span<const Pose> pose, std::span<const BodyMotion> motion,
                             const PeriodicBox& box, double max_reach, const ContactGroup<L>&... groups) {
    StripSchedule s;
    s.threads = threads;
    const int strips = 2 * threads;
    const double width = box.width / strips;
    const std::size_t N = pose.size();
    s.usable = threads > 1 && box.periodic() && width > max_reach;
    constexpr std::size_t G = sizeof...(L);
    s.lists.assign(3, std::vector<std::vector<std::vector<std::uint32_t>>>(threads, std::vector<std::vector<std::uint32_t>>(G)));
    s.serial.assign(G, {});
    s.body_strip.resize(N);
    for (std::size_t b = 0; b < N; ++b)
        s.body_strip[b] = s.usable ? std::min(strips - 1, static_cast<int>(box.wrap(pose[b].x.x()) / width)) : 0;
    s.fixed.assign(motion.size(), false);
    for (std::size_t b = N; b < motion.size(); ++b)
        s.fixed[b] = motion[b].inv_mass_x == 0.0 && motion[b].inv_mass_y == 0.0 && motion[b].inv_inertia == 0.0;
    // the thread of each particle's free-wall contacts (−1: none yet, −2: two threads' walls)
    std::vector<int> wall_thread(N, -1);
    auto note_walls = [&](const auto& g) {
        for (const auto& r : g.rows) {
            if ((r.i >= N) == (r.j >= N) || s.fixed[r.i] || s.fixed[r.j]) continue;
            const std::uint32_t particle = r.i < N ? r.i : r.j, wall = r.i < N ? r.j : r.i;
            const int t = static_cast<int>((wall - N) % static_cast<std::uint32_t>(threads));
            int& w = wall_thread[particle];
            w = (w == -1 || w == t) ? t : -2;
        }
    };
    (note_walls(groups), ...);
    std::size_t gi = 0;
    auto place = [&](const auto& g) {
        // phase 0 in sweep order: strip 2t, boundary 2t|2t+1, strip 2t+1
        std::vector<std::vector<std::uint32_t>> own(static_cast<std::size_t>(3 * threads));
        auto own_strip = [&](int strip) -> std::vector<std::uint32_t>& {
            return own[static_cast<std::size_t>(3 * (strip / 2) + (strip % 2 == 0 ? 0 : 2))];
        };
        for (std::uint32_t c = 0; c < g.size(); ++c) {
            const auto& r = g.rows[c];
            if (!s.usable) {
                s.serial[gi].push_back(c);
                continue;
            }
            if (r.i >= N || r.j >= N) {  // a wall contact (or wall-wall: serial)
                const std::uint32_t particle = r.i < N ? r.i : r.j;
                if ((r.i < N) != (r.j < N) && (s.fixed[r.i] || s.fixed[r.j])) {  // with the particle's strip
                    own_strip(s.body_strip[particle]).push_back(c);
                    continue;
                }
                const int t = (r.i >= N && r.j >= N) ? -2 : wall_thread[particle];
                if (t < 0)
                    s.serial[gi].push_back(c);
                else
                    s.lists[2][t][gi].push_back(c);
                continue;
            }
            const int a = s.body_strip[r.i], b = s.body_strip[r.j];
            if (a == b) {
                own_strip(a).push_back(c);
                continue;
            }
            const int lo = (b == (a + 1) % strips) ? a : ((a == (b + 1) % strips) ? b : -1);
            if (lo < 0)
                s.serial[gi].push_back(c);
            else if (lo % 2 == 0)
                own[static_cast<std::size_t>(3 * (lo / 2) + 1)].push_back(c);
            else
                s.lists[1][lo / 2][gi].push_back(c);
        }
        for (int t = 0; t < threads; ++t)
            for (int k = 0; k < 3; ++k) {
                const auto& part = own[static_cast<std::size_t>(3 * t + k)];
                s.lists[0][t][gi].insert(s.lists[0][t][gi].end(), part.begin(), part.end());
            }
        ++gi;
    };
    (place(groups), ...);
    return s;
}

/// NLGS over the groups with the strip schedule on a thread team.
///
/// Memory layout (what makes it scale): the bodies' velocities are gathered
/// into strip order, each strip's block padded apart from the next, and each
/// thread's contacts of each phase are copied into rows of their own, so the
/// threads share no cache line inside a phase; the impulses and velocities
/// are scattered back at the end. The whole solve is one job of the team:
/// per iteration, three barriers (four with serial contacts) and no system
/// call. The norms are double-buffered so that every thread
/// evaluates the stopping test itself from the same sums, in thread order.
template <ContactLaw... L>
NlgsResult parallel_nlgs(ThreadTeam& team, const StripSchedule& sched, std::span<BodyMotion> motion,
                         const NlgsSettings& s, ContactGroup<L>&... groups) {
    NlgsResult res;
    const std::size_t contacts = (groups.size() + ... + std::size_t{0});
    if (contacts == 0) {
        res.converged = true;
        return res;
    }
    const int T = team.size();
    const std::size_t N = sched.body_strip.size();
    const int strips = 2 * T;

    // gather: particles by strip, each strip's block padded, then the walls
    std::vector<std::uint32_t> slot(motion.size());
    std::vector<std::size_t> strip_start(static_cast<std::size_t>(strips) + 1, 0);
    for (std::size_t b = 0; b < N; ++b) ++strip_start[static_cast<std::size_t>(sched.body_strip[b]) + 1];
    for (int k = 0; k < strips; ++k)
        strip_start[k + 1] += strip_start[k] + detail::strip_padding;
    {
        std::vector<std::size_t> next(strip_start.begin(), strip_start.end() - 1);
        for (std::size_t b = 0; b < N; ++b)
            slot[b] = static_cast<std::uint32_t>(next[static_cast<std::size_t>(sched.body_strip[b])]++);
    }
    const std::size_t wall_start = strip_start[static_cast<std::size_t>(strips)];
    const std::size_t walls = motion.size() - N;
    for (std::size_t b = N; b < motion.size(); ++b) slot[b] = static_cast<std::uint32_t>(wall_start + (b - N));
    // thread t's private copy of fixed wall b: wall_start + t·W + (b − N) (t = 0: the shared slot)
    auto slot_of = [&](std::uint32_t b, int t) {
        return (b >= N && sched.fixed[b]) ? static_cast<std::uint32_t>(wall_start + static_cast<std::size_t>(t) * walls + (b - N))
                                          : slot[b];
    };
    std::vector<BodyMotion> local(wall_start + static_cast<std::size_t>(T) * walls);
    for (std::size_t b = 0; b < motion.size(); ++b)
        for (int t = 0; t < T; ++t) local[slot_of(static_cast<std::uint32_t>(b), t)] = motion[b];
    const std::span<BodyMotion> lm(local);

    // rows per (phase, thread) and the serial rows, body indices remapped
    auto copy_rows = [&](const auto& g, const std::vector<std::uint32_t>& list, int t) {
        std::vector<std::remove_cvref_t<decltype(g.rows[0])>> rows;
        rows.reserve(list.size());
        for (auto c : list) {
            auto r = g.rows[c];
            r.i = slot_of(r.i, t);
            r.j = slot_of(r.j, t);
            rows.push_back(r);
        }
        return rows;
    };
    std::tuple<std::vector<std::vector<ContactRow<L::dofs>>>...> phase_rows;  // [group][phase · T + thread]
    std::tuple<std::vector<ContactRow<L::dofs>>...> serial_rows;              // [group]
    auto build = [&](auto& g, auto index) {
        constexpr std::size_t I = decltype(index)::value;
        auto& pr = std::get<I>(phase_rows);
        pr.resize(static_cast<std::size_t>(3 * T));
        for (int p = 0; p < 3; ++p)
            for (int t = 0; t < T; ++t) pr[static_cast<std::size_t>(p * T + t)] = copy_rows(g, sched.lists[p][t][I], t);
        std::get<I>(serial_rows) = copy_rows(g, sched.serial[I], 0);
    };
    detail::forward_each(build, groups...);

    bool has_serial = false;
    for (const auto& list : sched.serial) has_serial = has_serial || !list.empty();
    std::vector<detail::NormSums> sums[2] = {std::vector<detail::NormSums>(T), std::vector<detail::NormSums>(T)};
    auto one_thread = [&](int t) {
        NlgsResult mine;
        // one thread's sweep over the rows of phase p (p < 0: the serial rows), in group order
        auto sweep_phase = [&](int p, bool forward, detail::NormSums& out) {
            auto one = [&](auto& /*group*/, auto index) {
                constexpr std::size_t I = decltype(index)::value;
                using Law = std::tuple_element_t<I, std::tuple<L...>>;
                auto& rows = p < 0 ? std::get<I>(serial_rows) : std::get<I>(phase_rows)[static_cast<std::size_t>(p * T + t)];
                detail::sweep_rows<Law>(rows, lm, forward, out);
            };
            if (forward)
                detail::forward_each(one, groups...);
            else
                detail::reverse_each(one, groups...);
        };
        for (int it = 0; it < s.max_iterations; ++it) {
            const bool forward = (it % 2) == 0;
            detail::NormSums out;  // on this thread's stack: the shared array is written once per iteration
            if (forward) {
                for (int p = 0; p < 3; ++p) {
                    sweep_phase(p, true, out);
                    if (p < 2 || has_serial) team.barrier();
                }
                if (has_serial && t == 0) sweep_phase(-1, true, out);
            } else {
                if (has_serial) {
                    if (t == 0) sweep_phase(-1, false, out);
                    team.barrier();
                }
                for (int p = 2; p >= 0; --p) {
                    sweep_phase(p, false, out);
                    if (p > 0) team.barrier();
                }
            }
            sums[it % 2][static_cast<std::size_t>(t)] = out;
            team.barrier();  // the iteration is over: everyone reads the same sums
            detail::NormSums total;
            for (const auto& x : sums[it % 2]) {  // in thread order: deterministic
                total.dU2 += x.dU2;
                total.WR2 += x.WR2;
                total.max_dU2 = std::max(total.max_dU2, x.max_dU2);
                total.count += x.count;
            }
            mine.iterations = it + 1;
            mine.updates += contacts;
            if (detail::converged_norms(total, mine, s)) {
                mine.converged = true;
                break;
            }
        }
        if (t == 0) res = mine;
    };
    team.run(std::function<void(int)>(one_thread));

    // scatter back: impulses to the groups' rows, velocities to the bodies
    auto scatter = [&](auto& g, auto index) {
        constexpr std::size_t I = decltype(index)::value;
        auto put_back = [&](const std::vector<std::uint32_t>& list, const auto& rows) {
            for (std::size_t k = 0; k < list.size(); ++k) g.rows[list[k]].R = rows[k].R;
        };
        for (int p = 0; p < 3; ++p)
            for (int t = 0; t < T; ++t)
                put_back(sched.lists[p][t][I], std::get<I>(phase_rows)[static_cast<std::size_t>(p * T + t)]);
        put_back(sched.serial[I], std::get<I>(serial_rows));
    };
    detail::forward_each(scatter, groups...);
    for (std::size_t b = 0; b < motion.size(); ++b) motion[b] = local[slot[b]];
    return res;
}

}  // namespace gouge
