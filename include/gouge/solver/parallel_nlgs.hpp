#pragma once
// A parallel NLGS that keeps Gauss–Seidel's convergence and is deterministic
// for a given thread count. The periodic cell is cut into 2T vertical strips
// of equal width (T threads); a contact whose two particles lie in one strip
// is that strip's, one whose particles lie in neighbouring strips s and s+1
// belongs to the boundary s|s+1. Contacts of different strips touch disjoint
// bodies, and so do those of the boundaries 0|1, 2|3, ... and those of
// 1|2, 3|4, ..., so one sweep is
//   phase 0: every strip's contacts, strips 2t and 2t+1 by thread t;
//   phase 1: the boundaries 2t|2t+1, by thread t;
//   phase 2: the boundaries 2t+1|2t+2, by thread t;
//   serial:  the wall contacts (they share a wall body) and any contact
//            spanning more than two strips, by thread 0;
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
};

namespace detail {

/// Gauss–Seidel over the listed contacts of a group, forward or backward.
template <ContactLaw L>
inline void sweep_listed(ContactGroup<L>& g, const std::vector<std::uint32_t>& list, std::span<BodyMotion> motion,
                         bool forward, NormSums& sums) {
    const std::size_t n = list.size();
    for (std::size_t k = 0; k < n; ++k) update_contact<L>(g.rows[list[forward ? k : n - 1 - k]], motion, sums);
    sums.count += n;
}

/// f(g) for each group, last first.
template <class F, class G, class... Gs>
inline void reverse_each(F& f, G& g, Gs&... rest) {
    if constexpr (sizeof...(Gs) > 0) reverse_each(f, rest...);
    f(g);
}

}  // namespace detail

/// The schedule for T threads of the given groups, from the particles' x
/// (particles are bodies 0..N−1; walls follow) in a cell of period L.
template <ContactLaw... L>
StripSchedule strip_schedule(int threads, std::span<const Pose> pose, const PeriodicBox& box, double max_reach,
                             const ContactGroup<L>&... groups) {
    StripSchedule s;
    s.threads = threads;
    const int strips = 2 * threads;
    const double width = box.width / strips;
    s.usable = threads > 1 && box.periodic() && width > max_reach;
    constexpr std::size_t G = sizeof...(L);
    s.lists.assign(3, std::vector<std::vector<std::vector<std::uint32_t>>>(threads, std::vector<std::vector<std::uint32_t>>(G)));
    s.serial.assign(G, {});
    std::size_t gi = 0;
    auto place = [&](const auto& g) {
        for (std::uint32_t c = 0; c < g.size(); ++c) {
            const auto& r = g.rows[c];
            if (!s.usable || r.i >= pose.size() || r.j >= pose.size()) {
                s.serial[gi].push_back(c);
                continue;
            }
            auto strip = [&](std::uint32_t b) {
                return std::min(strips - 1, static_cast<int>(box.wrap(pose[b].x.x()) / width));
            };
            const int a = strip(r.i), b = strip(r.j);
            if (a == b) {
                s.lists[0][a / 2][gi].push_back(c);
            } else {
                const int lo = (b == (a + 1) % strips) ? a : ((a == (b + 1) % strips) ? b : -1);
                if (lo < 0)
                    s.serial[gi].push_back(c);
                else
                    s.lists[lo % 2 == 0 ? 1 : 2][lo / 2][gi].push_back(c);
            }
        }
        ++gi;
    };
    (place(groups), ...);
    return s;
}

/// NLGS over the groups with the strip schedule on a thread team.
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
    std::vector<detail::NormSums> sums(T);
    bool forward = true;
    auto one_thread = [&](int t) {
        sums[t] = {};
        // one sweep over per-group lists (groups in reverse order when backward)
        auto sweep_lists = [&](const std::vector<std::vector<std::uint32_t>>& per_group) {
            std::size_t gi = 0;
            if (forward) {
                ((detail::sweep_listed(groups, per_group[gi++], motion, true, sums[t])), ...);
            } else {
                gi = sizeof...(L);
                auto back = [&](auto& g) { detail::sweep_listed(g, per_group[--gi], motion, false, sums[t]); };
                detail::reverse_each(back, groups...);
            }
        };
        if (forward) {
            for (int p = 0; p < 3; ++p) {
                sweep_lists(sched.lists[p][t]);
                team.barrier();
            }
            if (t == 0) sweep_lists(sched.serial);
        } else {
            if (t == 0) sweep_lists(sched.serial);
            team.barrier();
            for (int p = 2; p >= 0; --p) {
                sweep_lists(sched.lists[p][t]);
                if (p > 0) team.barrier();
            }
        }
    };
    const std::function<void(int)> job = one_thread;
    for (int it = 0; it < s.max_iterations; ++it) {
        forward = (it % 2) == 0;
        team.run(job);
        detail::NormSums total;
        for (const auto& x : sums) {  // in thread order: deterministic
            total.dU2 += x.dU2;
            total.WR2 += x.WR2;
            total.max_dU2 = std::max(total.max_dU2, x.max_dU2);
            total.count += x.count;
        }
        res.iterations = it + 1;
        res.updates += contacts;
        if (detail::converged_norms(total, res, s)) {
            res.converged = true;
            break;
        }
    }
    return res;
}

}  // namespace gouge
