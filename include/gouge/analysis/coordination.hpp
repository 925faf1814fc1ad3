#pragma once
// Coordination number z = 2 N_c / N_p over force-bearing contacts (r_n > 0),
// with and without floating particles (docs/method.md, "What is measured"). A particle floats when
// it has fewer than two force-bearing contacts once the floating particles
// are removed, recursively: the force-bearing network is the 2-core of the
// contact graph (Seidman 1983), computed with Boost.Graph's core_numbers
// (Batagelj & Zaversnik's O(E) algorithm). Each wall is one vertex of the
// graph, anchored so that it never floats (it is tied into a triangle with two
// ground vertices); a pair with several contact points (a side–side polygon
// contact) is one edge.
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/core_numbers.hpp>

#include "gouge/solver/contact_group.hpp"

namespace gouge {

/// Coordination of a packing.
struct Coordination {
    double z = 0.0;                 ///< 2 N_c / N over all particles
    double z_backbone = 0.0;        ///< same over the non-floating particles
    double floating_fraction = 0.0; ///< floating particles / N
};

/// An undirected edge of the contact graph.
using ContactEdge = std::pair<std::uint32_t, std::uint32_t>;

/// Force-bearing pairs (a point with r_n > 0), one edge per manifold, in the
/// manifolds' order whatever the rows' order.
template <ContactLaw P>
std::vector<ContactEdge> force_bearing_pairs(const ContactGroup<P>& pairs) {
    std::vector<char> bearing(pairs.manifolds.size(), 0);
    for (std::size_t c = 0; c < pairs.size(); ++c)
        if (pairs.rows[c].R[0] > 0.0) bearing[pairs.manifold[c]] = 1;
    std::vector<ContactEdge> edge;
    for (std::size_t m = 0; m < bearing.size(); ++m)
        if (bearing[m]) edge.emplace_back(pairs.manifolds[m].point[0].i, pairs.manifolds[m].point[0].j);
    return edge;
}

/// Core number of every vertex of the simple graph with `vertices` vertices
/// and the given edges (duplicates are ignored).
inline std::vector<int> core_numbers_of(std::size_t vertices, std::vector<ContactEdge> edges) {
    for (auto& e : edges)
        if (e.first > e.second) std::swap(e.first, e.second);
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
    Graph g(edges.begin(), edges.end(), vertices);
    std::vector<int> core(vertices, 0);
    boost::core_numbers(g, boost::make_iterator_property_map(core.begin(), boost::get(boost::vertex_index, g)));
    return core;
}

/// Floating particles (1) among N: outside the 2-core of the graph whose
/// vertices are the particles and the walls (body indices N, N+1, ...) and
/// whose edges are the force-bearing contacts.
template <ContactLaw W>
std::vector<char> floating_particles(std::size_t particles, const std::vector<ContactEdge>& pair_edges,
                                     const ContactGroup<W>& walls) {
    std::vector<ContactEdge> edges = pair_edges;
    std::uint32_t bodies = static_cast<std::uint32_t>(particles);
    for (const auto& r : walls.rows) {
        if (!(r.R[0] > 0.0)) continue;
        edges.emplace_back(r.i, r.j);
        bodies = std::max(bodies, r.j + 1);
    }
    // ground: two anchors joined to each other and to every wall
    const std::uint32_t g1 = bodies, g2 = bodies + 1;
    edges.emplace_back(g1, g2);
    for (std::uint32_t w = static_cast<std::uint32_t>(particles); w < bodies; ++w) {
        edges.emplace_back(w, g1);
        edges.emplace_back(w, g2);
    }
    const auto core = core_numbers_of(bodies + 2, std::move(edges));
    std::vector<char> floating(particles, 0);
    for (std::size_t i = 0; i < particles; ++i) floating[i] = core[i] < 2;
    return floating;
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
