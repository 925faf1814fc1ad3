#pragma once
// The decomposition of one NLGS sweep into blocks that touch disjoint bodies
// (domain decomposition of the Gauss–Seidel sweep; Renouf, Dubois & Alart,
// J. Comput. Appl. Math. 168, 2004, discuss such parallel NSCD sweeps).
//
// The periodic cell is cut into S vertical strips of equal width (S a
// multiple of 4, fixed by the scene: strip_count()). A contact whose two
// particles lie in one strip is that strip's; one whose particles lie in
// neighbouring strips s and s+1 belongs to the boundary s|s+1. One sweep is
//   phase 0: block k (k < S/2) is strip 2k, the boundary 2k|2k+1, strip 2k+1,
//            with the contacts of their particles on fixed walls;
//   phase 1: block k is the boundary 2k+1|2k+2;
//   phase 2: block w holds the contacts of free wall w (a particle touching
//            two free walls sends its wall contacts to the serial list);
//   serial:  anything left (a contact spanning more than two strips).
// The blocks of one phase share no body that the sweep writes, so they may be
// swept in any order or at once: the result depends on the schedule, which
// depends on the scene (its width, its particles' reach), never on the
// number of threads that sweep it. A strip is also the unit one would give
// to another process (its particles, its two boundaries with its neighbours).
#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "gouge/core/periodic_box.hpp"
#include "gouge/solver/contact_group.hpp"

namespace gouge {

/// Which contacts each block of each phase sweeps.
struct StripSchedule {
    static constexpr int phases = 3;
    int strips = 0;  ///< S; 0: the cell is too narrow for strips (sweep serially)
    /// [phase][block][group] -> contact indices of the group, in sweep order
    std::array<std::vector<std::vector<std::vector<std::uint32_t>>>, phases> blocks;
    std::vector<std::vector<std::uint32_t>> serial;  ///< [group] -> indices swept after the phases
    std::vector<int> body_strip;                     ///< strip of each particle
    /// The particles strip by strip, each strip's from the bottom up: the order
    /// in which the strip NLGS lays out their velocities (parallel_nlgs.hpp),
    /// so that a strip's rows, which come in the grid's bottom-up order, walk
    /// its bodies forwards (empty: the particles' own order)
    std::vector<std::uint32_t> strip_order;
    std::vector<bool> fixed;                         ///< [body] whether a wall is fixed (never written)

    [[nodiscard]] bool usable() const { return strips > 0; }
    [[nodiscard]] std::size_t block_count(int phase) const { return blocks[static_cast<std::size_t>(phase)].size(); }
    [[nodiscard]] std::size_t total_blocks() const {
        return blocks[0].size() + blocks[1].size() + blocks[2].size();
    }
};

/// S for a cell of period `width` whose contacts reach at most `max_reach`
/// (two bounding radii plus the alert distance): the largest multiple of 4,
/// at most `most` (itself rounded down to a multiple of 4, at most 64), whose
/// strips are wider than the reach; 0 if not even 4 fit.
/// A multiple of 4 gives each of two threads (or four, from 8 strips) equal
/// shares of every phase.
[[nodiscard]] inline int strip_count(double width, double max_reach, int most = 64) {
    if (!(width > 0.0) || !(max_reach > 0.0)) return 0;
    const double fit = width / max_reach;
    int s = 4 * static_cast<int>(std::min({fit, 64.0, static_cast<double>(most)}) / 4.0);
    while (s >= 4 && !(width / s > max_reach)) s -= 4;  // strictly wider than the reach
    return s >= 4 ? s : 0;
}

/// The schedule of `strips` strips (strip_count(); 0: none, all serial) for the
/// given groups, from the particles' x (particles are bodies 0..N−1, walls follow).
template <ContactLaw... L>
StripSchedule strip_schedule(int strips, std::span<const Pose> pose, std::span<const BodyMotion> motion,
                             const PeriodicBox& box, const ContactGroup<L>&... groups) {
    StripSchedule s;
    constexpr std::size_t G = sizeof...(L);
    const std::size_t N = pose.size();
    s.strips = (strips >= 4 && strips % 2 == 0 && box.periodic()) ? strips : 0;
    s.serial.assign(G, {});
    s.fixed.assign(motion.size(), false);
    std::vector<std::uint32_t> free_wall_block(motion.size(), 0);
    std::size_t free_walls = 0;
    for (std::size_t b = N; b < motion.size(); ++b) {
        s.fixed[b] = motion[b].inv_mass_x == 0.0 && motion[b].inv_mass_y == 0.0 && motion[b].inv_inertia == 0.0;
        if (!s.fixed[b]) free_wall_block[b] = static_cast<std::uint32_t>(free_walls++);
    }
    const std::size_t half = static_cast<std::size_t>(s.strips / 2);
    s.blocks[0].assign(half, std::vector<std::vector<std::uint32_t>>(G));
    s.blocks[1].assign(half, std::vector<std::vector<std::uint32_t>>(G));
    s.blocks[2].assign(s.usable() ? free_walls : 0, std::vector<std::vector<std::uint32_t>>(G));
    s.body_strip.assign(N, 0);
    if (!s.usable()) {
        std::size_t gi = 0;
        auto all_serial = [&](const auto& g) {
            for (std::uint32_t c = 0; c < g.size(); ++c) s.serial[gi].push_back(c);
            ++gi;
        };
        (all_serial(groups), ...);
        return s;
    }
    const double strip_width = box.width / s.strips;
    for (std::size_t b = 0; b < N; ++b)
        s.body_strip[b] = std::min(s.strips - 1, static_cast<int>(box.wrap(pose[b].x.x()) / strip_width));
    s.strip_order.resize(N);
    for (std::size_t b = 0; b < N; ++b) s.strip_order[b] = static_cast<std::uint32_t>(b);
    std::sort(s.strip_order.begin(), s.strip_order.end(), [&](std::uint32_t a, std::uint32_t b) {
        if (s.body_strip[a] != s.body_strip[b]) return s.body_strip[a] < s.body_strip[b];
        if (pose[a].x.y() != pose[b].x.y()) return pose[a].x.y() < pose[b].x.y();
        return a < b;
    });
    // the free wall of each particle's free-wall contacts (−1: none yet, −2: two of them)
    std::vector<std::int64_t> wall_of(N, -1);
    auto note_walls = [&](const auto& g) {
        for (const auto& r : g.rows) {
            if ((r.i >= N) == (r.j >= N) || s.fixed[r.i] || s.fixed[r.j]) continue;
            const std::uint32_t particle = r.i < N ? r.i : r.j, wall = r.i < N ? r.j : r.i;
            std::int64_t& w = wall_of[particle];
            w = (w == -1 || w == wall) ? wall : -2;
        }
    };
    (note_walls(groups), ...);
    std::size_t gi = 0;
    auto place = [&](const auto& g) {
        // phase 0 in sweep order: strip 2k, boundary 2k|2k+1, strip 2k+1
        std::vector<std::vector<std::uint32_t>> part(3 * half);
        auto own_strip = [&](int strip) -> std::vector<std::uint32_t>& {
            return part[static_cast<std::size_t>(3 * (strip / 2) + (strip % 2 == 0 ? 0 : 2))];
        };
        for (std::uint32_t c = 0; c < g.size(); ++c) {
            const auto& r = g.rows[c];
            if (r.i >= N || r.j >= N) {  // a wall contact (wall–wall: serial)
                if (r.i >= N && r.j >= N) {
                    s.serial[gi].push_back(c);
                    continue;
                }
                const std::uint32_t particle = r.i < N ? r.i : r.j;
                if (s.fixed[r.i] || s.fixed[r.j]) {  // swept with the particle's strip
                    own_strip(s.body_strip[particle]).push_back(c);
                    continue;
                }
                const std::int64_t w = wall_of[particle];
                if (w < 0)
                    s.serial[gi].push_back(c);
                else
                    s.blocks[2][free_wall_block[static_cast<std::size_t>(w)]][gi].push_back(c);
                continue;
            }
            const int a = s.body_strip[r.i], b = s.body_strip[r.j];
            if (a == b) {
                own_strip(a).push_back(c);
                continue;
            }
            const int lo = (b == (a + 1) % s.strips) ? a : ((a == (b + 1) % s.strips) ? b : -1);
            if (lo < 0)
                s.serial[gi].push_back(c);
            else if (lo % 2 == 0)
                part[static_cast<std::size_t>(3 * (lo / 2) + 1)].push_back(c);
            else
                s.blocks[1][static_cast<std::size_t>(lo / 2)][gi].push_back(c);
        }
        for (std::size_t k = 0; k < half; ++k)
            for (std::size_t q = 0; q < 3; ++q)
                s.blocks[0][k][gi].insert(s.blocks[0][k][gi].end(), part[3 * k + q].begin(), part[3 * k + q].end());
        ++gi;
    };
    (place(groups), ...);
    return s;
}

}  // namespace gouge
