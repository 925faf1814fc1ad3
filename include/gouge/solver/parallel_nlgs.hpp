#pragma once
// NLGS over the blocks of a strip schedule (strip_schedule.hpp), on T
// OpenMP threads or on one: the blocks of a phase touch disjoint bodies, so
// sweeping them at once or one after another gives the same bits, and the
// convergence norms are summed per block and combined in block order. The
// trajectory therefore depends on the schedule (fixed by the scene), not on
// T: --threads 1 and --threads 2 give the same state hash.
//
// One iteration, forward: phase 0, then phase 1, then (after a barrier) phase
// 2 if a free wall has contacts, then (after a barrier) the serial contacts on
// thread 0 if there are any, then a barrier; backward sweeps run the phases,
// their blocks and every list in reverse. Phases 0 and 1 meet by point-to-point
// flags, not a barrier (PhaseProgress): forward, a thread's boundary blocks
// touch only its own strips except the last one, which waits for the one
// neighbour that owns the other strip; backward, its phase-0 blocks need only
// its own boundary blocks except the last one swept (block `from`), which
// waits for the neighbour that owns boundary block from − 1. The order of
// every two updates that share a body is the barriers' order, so the bits are
// the same. A Lees–Edwards cell's
// contacts across its sliding boundary (image_contacts.hpp) all load the
// cell's height, one body: they are swept after the serial list, on thread 0. Thread t of T sweeps the
// blocks [t B / T, (t + 1) B / T) of a phase of B blocks (a static partition).
// Threads wait at the barriers as OpenMP's runtime makes them (GCC's libgomp
// spins briefly, then sleeps; it spins less when threads outnumber the
// cores). Without OpenMP the same code runs on one thread.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <thread>
#include <tuple>
#include <type_traits>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "gouge/core/error.hpp"
#include "gouge/law/coulomb.hpp"
#include "gouge/solver/image_contacts.hpp"
#include "gouge/solver/nlgs.hpp"
#include "gouge/solver/strip_schedule.hpp"

namespace gouge {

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

/// The thread's share [first, last) of n blocks among T threads.
inline std::pair<std::size_t, std::size_t> block_share(std::size_t n, int t, int T) {
    const auto tt = static_cast<std::size_t>(t), TT = static_cast<std::size_t>(T);
    return {n * tt / TT, n * (tt + 1) / TT};
}

/// The thread whose share (block_share) of n blocks among T threads holds block k.
inline int block_owner(std::size_t k, std::size_t n, int T) {
    int t = 0;
    while (t + 1 < T && block_share(n, t + 1, T).first <= k) ++t;
    return t;
}

/// Point-to-point flags between the strips' phases: thread t publishes the
/// iteration whose first phase it has swept, and a thread that needs a
/// neighbour's strips waits for that iteration's flag (release/acquire, so the
/// neighbour's velocities are visible). Each flag has a cache line of its own.
class PhaseProgress {
public:
    explicit PhaseProgress(int threads) : flags_(static_cast<std::size_t>(threads)) {}
    void publish(int t, int iteration) {
        flags_[static_cast<std::size_t>(t)].done.store(iteration + 1, std::memory_order_release);
    }
    void wait_for(int t, int iteration) const {
        const auto& flag = flags_[static_cast<std::size_t>(t)].done;
        // spin briefly, then give the core away: threads may outnumber the free cores (ctest -j)
        for (int spins = 0; flag.load(std::memory_order_acquire) <= iteration; ++spins) {
            if (spins < 4096)
                pause();
            else
                std::this_thread::yield();
        }
    }

private:
    struct alignas(64) Flag {
        std::atomic<int> done{0};
    };
    static void pause() {
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();
#endif
    }
    std::vector<Flag> flags_;
};

}  // namespace detail

namespace detail {
/// No contacts across a sliding boundary (a cell with walls).
struct NoImages {
    using law_type = Coulomb;
};

template <class Images, ContactLaw... L>
NlgsResult strip_nlgs_impl(const StripSchedule& sched, int threads, std::span<BodyMotion> motion,
                           const NlgsSettings& s, Images* images, ContactGroup<L>&... groups) {
    require(sched.usable(), "strip NLGS: the schedule has no strips");
    require(threads >= 1, "strip NLGS: need at least one thread");
    constexpr bool with_images = !std::is_same_v<Images, NoImages>;
    NlgsResult res;
    std::size_t image_count = 0;
    if constexpr (with_images) image_count = images->size();
    const std::size_t contacts = (groups.size() + ... + std::size_t{0}) + image_count;
    if (contacts == 0) {
        res.converged = true;
        return res;
    }
    const std::size_t N = sched.body_strip.size();
    const int strips = sched.strips;
    const std::size_t half = static_cast<std::size_t>(strips / 2);
    const std::size_t widest = std::max({sched.block_count(0), sched.block_count(1), sched.block_count(2)});
    const int T = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), std::max<std::size_t>(widest, 1)));

    // gather: particles by strip, each strip's block padded, then the walls
    std::vector<std::uint32_t> slot(motion.size());
    std::vector<std::size_t> strip_start(static_cast<std::size_t>(strips) + 1, 0);
    for (std::size_t b = 0; b < N; ++b) ++strip_start[static_cast<std::size_t>(sched.body_strip[b]) + 1];
    for (int k = 0; k < strips; ++k) strip_start[k + 1] += strip_start[k] + detail::strip_padding;
    {
        std::vector<std::size_t> next(strip_start.begin(), strip_start.end() - 1);
        const bool ordered = sched.strip_order.size() == N;
        for (std::size_t k = 0; k < N; ++k) {
            const std::size_t b = ordered ? sched.strip_order[k] : k;
            slot[b] = static_cast<std::uint32_t>(next[static_cast<std::size_t>(sched.body_strip[b])]++);
        }
    }
    const std::size_t wall_start = strip_start[static_cast<std::size_t>(strips)];
    const std::size_t walls = motion.size() - N;
    for (std::size_t b = N; b < motion.size(); ++b) slot[b] = static_cast<std::uint32_t>(wall_start + (b - N));
    // block k's private copy of fixed wall b: wall_start + k·(W + padding) + (b − N) (k = 0: the shared
    // slot), the copies padded apart so that no two blocks write one cache line
    const std::size_t copy_stride = walls + detail::strip_padding;
    auto slot_of = [&](std::uint32_t b, std::size_t copy) {
        return (b >= N && sched.fixed[b]) ? static_cast<std::uint32_t>(wall_start + copy * copy_stride + (b - N))
                                          : slot[b];
    };
    const std::size_t copies = std::max<std::size_t>(half, 1);
    std::vector<BodyMotion> local(wall_start + copies * copy_stride);
    for (std::size_t b = 0; b < motion.size(); ++b)
        for (std::size_t k = 0; k < copies; ++k) local[slot_of(static_cast<std::uint32_t>(b), k)] = motion[b];
    const std::span<BodyMotion> lm(local);

    // rows per (phase, block) and the serial rows, body indices remapped
    auto copy_rows = [&](const auto& g, const std::vector<std::uint32_t>& list, std::size_t copy) {
        std::vector<std::remove_cvref_t<decltype(g.rows[0])>> rows;
        rows.reserve(list.size());
        for (auto c : list) {
            auto r = g.rows[c];
            r.i = slot_of(r.i, copy);
            r.j = slot_of(r.j, copy);
            rows.push_back(r);
        }
        return rows;
    };
    // block index of (phase, block) in one flat list: phase 0's, then 1's, then 2's; the serial rows last
    std::array<std::size_t, StripSchedule::phases + 1> first{};
    for (int p = 0; p < StripSchedule::phases; ++p) first[p + 1] = first[p] + sched.block_count(p);
    const std::size_t serial_block = first[StripSchedule::phases];
    std::tuple<std::vector<std::vector<RowOf<L>>>...> block_rows;  // [group][flat block]
    auto build = [&](auto& g, auto index) {
        constexpr std::size_t I = decltype(index)::value;
        auto& br = std::get<I>(block_rows);
        br.resize(serial_block + 1);
        for (int p = 0; p < StripSchedule::phases; ++p)
            for (std::size_t k = 0; k < sched.block_count(p); ++k)
                br[first[p] + k] = copy_rows(g, sched.blocks[p][k][I], p == 0 ? k : 0);
        br[serial_block] = copy_rows(g, sched.serial[I], 0);
    };
    detail::forward_each(build, groups...);

    // the image rows, remapped, with the height's slot: swept after the serial rows
    using ImageLaw = typename Images::law_type;
    ContactGroup<ImageLaw> image_rows;
    std::uint32_t height_slot = 0;
    if constexpr (with_images) {
        height_slot = slot[images->height];
        image_rows.rows.reserve(image_count);
        for (auto r : images->group.rows) {
            r.i = slot_of(r.i, 0);
            r.j = slot_of(r.j, 0);
            image_rows.rows.push_back(r);
        }
    }
    const std::size_t image_block = serial_block + 1;  // the image rows' sums

    // phase 2 has a block per body beyond the particles that is not fixed, the Lees–Edwards cell's
    // height too (whose rows are the image rows): barriers around it only if one of its blocks has rows
    bool has_free_walls = false;
    for (const auto& block : sched.blocks[2])
        for (const auto& list : block) has_free_walls = has_free_walls || !list.empty();
    bool has_serial = image_count > 0;
    for (const auto& list : sched.serial) has_serial = has_serial || !list.empty();
    std::vector<detail::NormSums> sums[2] = {std::vector<detail::NormSums>(image_block + 1),
                                             std::vector<detail::NormSums>(image_block + 1)};
    // [group][flat block]: the active rows of each row list under skipping (NlgsSettings::skip_open)
    std::array<std::vector<std::vector<std::uint32_t>>, sizeof...(L)> block_active;
    for (auto& a : block_active) a.resize(s.skip_open > 0 ? serial_block + 1 : 0);
    // one thread's sweep over flat block `blk`, into that block's sums
    auto sweep_block = [&](std::size_t blk, bool forward, const detail::SkipClock& clock,
                           std::vector<detail::NormSums>& out) {
        detail::NormSums mine;
        mine.measured = clock.measures(s);
        auto one = [&](auto& /*group*/, auto index) {
            constexpr std::size_t I = decltype(index)::value;
            using Law = std::tuple_element_t<I, std::tuple<L...>>;
            auto skipping = [&] { return clock.policy(s.skip_open, block_active[I][blk]); };
            detail::with_policies(s, skipping, [&](const auto& relax, const auto& skip) {
                detail::sweep_rows<Law>(std::get<I>(block_rows)[blk], lm, forward, mine, relax, skip);
            });
        };
        if (forward)
            detail::forward_each(one, groups...);
        else
            detail::reverse_each(one, groups...);
        out[blk] = mine;
    };
    auto sweep_images = [&](bool forward, const detail::SkipClock& clock, std::vector<detail::NormSums>& out) {
        detail::NormSums mine;
        mine.measured = clock.measures(s);
        if constexpr (with_images) {
            ImageContacts<ImageLaw> local_images{image_rows, height_slot};
            detail::with_relaxation(s.relaxation,
                                    [&](const auto& relax) { sweep(local_images, lm, forward, mine, relax); });
        }
        out[image_block] = mine;
    };
    detail::PhaseProgress progress(T);
    auto one_thread = [&](int t, int team) {  // team: the threads OpenMP gave (at most T)
        NlgsResult mine;
        detail::SkipClock clock;  // every thread advances it from the same sums
        auto sweep_phase = [&](int p, bool forward, std::vector<detail::NormSums>& out) {
            const auto [from, to] = detail::block_share(sched.block_count(p), t, team);
            if (forward)
                for (std::size_t k = from; k < to; ++k) sweep_block(first[p] + k, true, clock, out);
            else
                for (std::size_t k = to; k-- > from;) sweep_block(first[p] + k, false, clock, out);
        };
        auto barrier = [] {
#ifdef _OPENMP
#pragma omp barrier
#endif
        };
        // phases 0 and 1 meet by flags, not a barrier: forward, a thread's phase-1 blocks but the last
        // touch only its own phase-0 strips, and its last one waits for the thread that owns the next
        // phase-0 block; backward, its phase-0 blocks but the last (block `from`, swept last) need only its
        // own phase-1 blocks, and that one waits for the owner of phase-1 block from − 1.
        const auto own = detail::block_share(half, t, team);
        const std::size_t own_from = own.first, own_to = own.second;
        const int next_owner = detail::block_owner(own_to % half, half, team);
        const int previous_owner = detail::block_owner((own_from + half - 1) % half, half, team);
        auto sweep_phase_0_then_1 = [&](int it, std::vector<detail::NormSums>& out) {
            for (std::size_t k = own_from; k < own_to; ++k) sweep_block(first[0] + k, true, clock, out);
            progress.publish(t, it);
            for (std::size_t k = own_from; k < own_to; ++k) {
                if (k + 1 == own_to) progress.wait_for(next_owner, it);
                sweep_block(first[1] + k, true, clock, out);
            }
        };
        auto sweep_phase_1_then_0 = [&](int it, std::vector<detail::NormSums>& out) {
            for (std::size_t k = own_to; k-- > own_from;) sweep_block(first[1] + k, false, clock, out);
            progress.publish(t, it);
            for (std::size_t k = own_to; k-- > own_from;) {
                if (k == own_from) progress.wait_for(previous_owner, it);
                sweep_block(first[0] + k, false, clock, out);
            }
        };
        for (int it = 0; it < s.max_iterations; ++it) {
            const bool forward = (it % 2) == 0;
            auto& out = sums[it % 2];
            if (forward) {
                sweep_phase_0_then_1(it, out);
                if (has_free_walls) {
                    barrier();
                    sweep_phase(2, true, out);
                }
                if (has_serial) {
                    barrier();
                    if (t == 0) {
                        sweep_block(serial_block, true, clock, out);
                        sweep_images(true, clock, out);
                    }
                }
            } else {
                if (has_serial) {
                    if (t == 0) {
                        sweep_images(false, clock, out);
                        sweep_block(serial_block, false, clock, out);
                    }
                    barrier();
                }
                if (has_free_walls) {
                    sweep_phase(2, false, out);
                    barrier();
                }
                sweep_phase_1_then_0(it, out);
            }
            barrier();  // the iteration is over: everyone reads the same sums
            detail::NormSums total;
            for (const auto& x : out) total.add(x);  // in block order: independent of T
            mine.iterations = it + 1;
            mine.updates += contacts - total.skipped;
            mine.skipped += total.skipped;
            mine.last_sweep_skipped = total.skipped;
            const bool met = clock.measures(s) && detail::converged_norms(total, mine, s);  // before advance()
            if (clock.advance(met, total.skipped)) {
                mine.converged = true;
                break;
            }
        }
        if (t == 0) res = mine;
    };
#ifdef _OPENMP
    if (T > 1) {
#pragma omp parallel num_threads(T)
        one_thread(omp_get_thread_num(), omp_get_num_threads());  // fewer if OpenMP gives fewer: still every block
    } else {
        one_thread(0, 1);
    }
#else
    one_thread(0, 1);
#endif

    // scatter back: impulses to the groups' rows, velocities to the bodies
    auto scatter = [&](auto& g, auto index) {
        constexpr std::size_t I = decltype(index)::value;
        auto put_back = [&](const std::vector<std::uint32_t>& list, const auto& rows) {
            for (std::size_t k = 0; k < list.size(); ++k) g.rows[list[k]].R = rows[k].R;
        };
        for (int p = 0; p < StripSchedule::phases; ++p)
            for (std::size_t k = 0; k < sched.block_count(p); ++k)
                put_back(sched.blocks[p][k][I], std::get<I>(block_rows)[first[p] + k]);
        put_back(sched.serial[I], std::get<I>(block_rows)[serial_block]);
    };
    detail::forward_each(scatter, groups...);
    if constexpr (with_images)
        for (std::size_t k = 0; k < image_count; ++k) images->group.rows[k].R = image_rows.rows[k].R;
    for (std::size_t b = 0; b < motion.size(); ++b) motion[b] = local[slot[b]];
    return res;
}
}  // namespace detail

/// NLGS over the groups with the strip schedule, on `threads` OpenMP threads
/// (at most one per block of the widest phase; 1: on the caller's thread).
///
/// Memory layout (what makes it scale): the bodies' velocities are gathered
/// into strip order (each strip's from the bottom up: StripSchedule::strip_order),
/// each strip's block padded apart from the next, and each
/// block's contacts are copied into rows of their own, so that no two blocks
/// share a cache line inside a phase; a fixed wall (never written) has a copy
/// per block of phase 0. The impulses and velocities are scattered back at the
/// end. The whole solve is one parallel region: per iteration, one wait on a
/// neighbour's flag and one barrier, plus one before the free walls' phase if
/// a free wall has contacts and one before the serial contacts if there are
/// any; no system call while the threads keep busy. The per-block norms are
/// double-buffered so that every thread evaluates the stopping test itself
/// from the same sums.
template <ContactLaw... L>
NlgsResult strip_nlgs(const StripSchedule& sched, int threads, std::span<BodyMotion> motion, const NlgsSettings& s,
                      ContactGroup<L>&... groups) {
    return detail::strip_nlgs_impl<detail::NoImages>(sched, threads, motion, s, nullptr, groups...);
}

/// The same with a Lees–Edwards cell's rows across its sliding boundary,
/// swept after the serial rows on thread 0 (they share the height's body).
template <ContactLaw IL, ContactLaw... L>
NlgsResult strip_nlgs(const StripSchedule& sched, int threads, std::span<BodyMotion> motion, const NlgsSettings& s,
                      ImageContacts<IL> images, ContactGroup<L>&... groups) {
    return detail::strip_nlgs_impl(sched, threads, motion, s, &images, groups...);
}

}  // namespace gouge
