#pragma once
// Coordination number z = 2 N_c / N_p over force-bearing contacts (r_n > 0),
// with and without floating particles: those with fewer than two
// force-bearing contacts (walls included), removed recursively, so that what
// remains is the 2-core of the contact graph (physics.md §6). A pair with
// several contact points (a side–side polygon contact) counts once.
#include <cstdint>
#include <vector>

#include "gouge/solver/contact_group.hpp"

namespace gouge {

/// Coordination of a packing.
struct Coordination {
    double z = 0.0;                 ///< 2 N_c / N over all particles
    double z_backbone = 0.0;        ///< same over the non-floating particles
    double floating_fraction = 0.0; ///< floating particles / N
};

/// Force-bearing pairs (r_n > 0), each pair once: points of one pair are
/// adjacent in the group, as the narrow phase emits them.
template <ContactLaw P>
std::vector<std::pair<std::uint32_t, std::uint32_t>> force_bearing_pairs(const ContactGroup<P>& pairs) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edge;
    for (const auto& r : pairs.rows) {
        if (!(r.R[0] > 0.0)) continue;
        if (!edge.empty() && edge.back() == std::make_pair(r.i, r.j)) continue;
        edge.emplace_back(r.i, r.j);
    }
    return edge;
}

/// Floating particles (1) of N: fewer than two force-bearing contacts, a wall
/// counting as one, removed recursively (peeling to the 2-core).
template <ContactLaw W>
std::vector<char> floating_particles(std::size_t particles,
                                     const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edge,
                                     const ContactGroup<W>& walls) {
    std::vector<int> degree(particles, 0);
    std::vector<std::vector<std::uint32_t>> adj(particles);
    for (auto [i, j] : edge) {
        ++degree[i];
        ++degree[j];
        adj[i].push_back(j);
        adj[j].push_back(i);
    }
    std::vector<int> wall_degree(particles, 0);
    for (const auto& r : walls.rows)
        if (r.R[0] > 0.0) wall_degree[r.i] = 1;
    std::vector<char> removed(particles, 0);
    std::vector<std::uint32_t> stack;
    for (std::uint32_t i = 0; i < particles; ++i)
        if (degree[i] + wall_degree[i] < 2) stack.push_back(i);
    while (!stack.empty()) {
        const std::uint32_t i = stack.back();
        stack.pop_back();
        if (removed[i]) continue;
        removed[i] = 1;
        for (std::uint32_t k : adj[i])
            if (!removed[k] && --degree[k] + wall_degree[k] < 2) stack.push_back(k);
    }
    return removed;
}

/// Coordination from the pair contacts and the wall contacts of N particles.
template <ContactLaw P, ContactLaw W>
Coordination coordination(std::size_t particles, const ContactGroup<P>& pairs, const ContactGroup<W>& walls) {
    Coordination z;
    if (particles == 0) return z;
    const auto edge = force_bearing_pairs(pairs);
    const auto floating = floating_particles(particles, edge, walls);
    z.z = 2.0 * static_cast<double>(edge.size()) / static_cast<double>(particles);
    std::size_t kept = 0, kept_edges = 0;
    for (std::uint32_t i = 0; i < particles; ++i) kept += !floating[i];
    for (auto [i, j] : edge) kept_edges += !floating[i] && !floating[j];
    z.floating_fraction = 1.0 - static_cast<double>(kept) / static_cast<double>(particles);
    z.z_backbone = kept > 0 ? 2.0 * static_cast<double>(kept_edges) / static_cast<double>(kept) : 0.0;
    return z;
}

}  // namespace gouge
