#pragma once
// Solvers for stand-alone 2D frictional contact problems u = W r + q
// (solver/fc2d_problem.hpp; read and written by io/fc2d_problem.hpp), as policies behind one call, solve_fc2d<Solver>:
//
// * Fc2dNlgs: nonlinear Gauss–Seidel over the contacts (Jean & Moreau 1992;
//   the method of moreau_jean.hpp, here on an assembled W), each local 2×2
//   problem solved exactly by the Coulomb law's solve (law/coulomb.hpp), for
//   a W block that need not be symmetric.
// * Fc2dActiveSetNewton: NLGS until the error is below `newton_from`, then a
//   primal–dual active-set method (Hintermüller, Ito & Kunisch 2002, which is
//   a semismooth Newton method): the contact statuses are predicted from
//   z = r − ρ u (ρ_i = 1/W_nn,i), the linear equations of those statuses
//   (open: r = 0; stick: u = 0; slide: u_n = 0, r_t = ±μ r_n) are solved with
//   a sparse LU, and the step repeats until the statuses stop changing. A
//   proximal term ε D (r − r_prev) keeps the equations of hyperstatic stick
//   sets (W singular) solvable; D = diag(W). A Newton step that does not
//   lower the error is rejected and NLGS sweeps resume from the best iterate.
//
// The error is the natural-map error of Siconos's fc2d_compute_error:
//   e = ‖r − Π_K(r − (u_n + μ|u_t|, u_t))‖₂ / ‖q‖  (not divided when ‖q‖ ≤ DBL_EPSILON),
// built from the Coulomb law's per-contact residual with ρ = 1; it keeps
// Siconos's normalisation so that its figures compare with Siconos's (the
// multibody solver's natural_map_error, solver/nlgs.hpp, takes ρ = 1/W_nn and
// divides by ‖R‖, which makes it a relative impulse error of each step).
// `relative_error` is the same always divided by ‖q‖. The solvers work on
// the problem scaled by s = ‖q‖ (r/s, q/s: the cone and the complementarity
// are homogeneous, so the solution scales exactly) and stop on the relative
// error, so a problem with ‖q‖ ~ 1e-19 is solved to the same relative
// accuracy as any other.
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <string>

#include "gouge/solver/fc2d_problem.hpp"
#include "gouge/law/coulomb.hpp"

namespace gouge {

/// Stopping rules.
struct Fc2dSettings {
    double tolerance = 1e-8;       ///< on the relative natural-map error
    long max_iterations = 100000;  ///< NLGS sweeps (Newton steps count as one each)
    int check_every = 10;          ///< sweeps between error evaluations
    double newton_from = 1e-3;     ///< Fc2dActiveSetNewton: NLGS error at which Newton starts
    int max_newton = 60;           ///< Newton steps at most
};

/// What a solve did.
struct Fc2dReport {
    std::string solver;
    long iterations = 0;
    double seconds = 0.0;
    double error = NAN;           ///< Siconos's fc2d_compute_error
    double relative_error = NAN;  ///< natural-map error / ‖q‖
    bool converged = false;
    std::string message;          ///< why it stopped when it did not converge
};

namespace fc2d {

using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

/// ‖r − Π_K(r − (u_n + μ|u_t|, u_t))‖₂ over all contacts, each contact's term
/// the Coulomb law's natural-map residual with ρ = 1; u = W r + q is computed into `u`.
inline double natural_map_norm(const Fc2dProblem& p, const Eigen::VectorXd& q, const Eigen::VectorXd& r,
                               Eigen::VectorXd& u) {
    u = p.W * r + q;
    double e = 0.0;
    for (int i = 0; i < p.contacts; ++i) {
        const int n = 2 * i, t = n + 1;
        e += Coulomb::natural_map_residual(LocalVector<2>{r[n], r[t]}, LocalVector<2>{u[n], u[t]}, p.mu[i], 1.0);
    }
    return std::sqrt(e);
}

/// One NLGS sweep over the contacts in order.
inline void nlgs_sweep(const Fc2dProblem& p, const Eigen::VectorXd& q, Eigen::VectorXd& r) {
    const RowMatrix& W = p.W;
    for (int i = 0; i < p.contacts; ++i) {
        const int n = 2 * i, t = n + 1;
        double un = q[n], ut = q[t], A[4] = {0.0, 0.0, 0.0, 0.0};
        for (RowMatrix::InnerIterator it(W, n); it; ++it) {
            un += it.value() * r[it.col()];
            if (it.col() == n) A[0] = it.value();
            if (it.col() == t) A[1] = it.value();
        }
        for (RowMatrix::InnerIterator it(W, t); it; ++it) {
            ut += it.value() * r[it.col()];
            if (it.col() == n) A[2] = it.value();
            if (it.col() == t) A[3] = it.value();
        }
        LocalProblem<2> local{{A[0], A[1], A[2], A[3]}, {un - A[0] * r[n] - A[1] * r[t], ut - A[2] * r[n] - A[3] * r[t]}, p.mu[i]};
        const LocalVector<2> R = Coulomb::solve(local);
        r[n] = R[0], r[t] = R[1];
    }
}

}  // namespace fc2d

/// What makes a problem hard: a W that is not symmetric, or whose symmetric
/// part is not positive semi-definite (then the problem is not monotone and
/// no solver is sure to converge). Inertia by Sylvester's law from a sparse
/// LDLᵀ factorisation of (W + Wᵀ)/2.
struct Fc2dDiagnosis {
    double asymmetry = 0.0;       ///< ‖W − Wᵀ‖ / ‖W‖
    int negative_eigenvalues = 0; ///< of (W + Wᵀ)/2 (−1: the factorisation failed)
    int zero_pivots = 0;          ///< pivots below 1e-12 ‖W‖ (singular directions)
};

/// Diagnoses a problem's matrix.
inline Fc2dDiagnosis diagnose_fc2d(const Fc2dProblem& p) {
    Fc2dDiagnosis d;
    const Eigen::SparseMatrix<double> W = p.W, Wt = W.transpose();
    const double norm = W.norm();
    d.asymmetry = norm > 0.0 ? (W - Wt).norm() / norm : 0.0;
    const Eigen::SparseMatrix<double> S = 0.5 * (W + Wt);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(S);
    if (ldlt.info() != Eigen::Success) {
        d.negative_eigenvalues = -1;
        return d;
    }
    const Eigen::VectorXd D = ldlt.vectorD();
    for (int k = 0; k < D.size(); ++k) {
        if (std::abs(D[k]) <= 1e-12 * norm)
            ++d.zero_pivots;
        else if (D[k] < 0.0)
            ++d.negative_eigenvalues;
    }
    return d;
}

/// Nonlinear Gauss–Seidel with exact local solves.
struct Fc2dNlgs {
    static constexpr const char* name = "nlgs";
    static constexpr bool newton_polish = false;  ///< NLGS sweeps only
};

/// NLGS, then primal–dual active-set (semismooth Newton) steps.
struct Fc2dActiveSetNewton {
    static constexpr const char* name = "nlgs-newton";
    static constexpr bool newton_polish = true;  ///< active-set Newton steps once the error is below newton_from
};

namespace fc2d {

// Active-set Newton step from r (scaled problem); returns false when the
// linear system cannot be solved. `changed` counts status changes.
inline bool newton_step(const Fc2dProblem& p, const Eigen::VectorXd& q, Eigen::VectorXd& r, std::vector<int>& status,
                        long& changed, double eps) {
    const int n2 = 2 * p.contacts;
    Eigen::VectorXd u = p.W * r + q;
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(static_cast<std::size_t>(p.W.nonZeros()) + n2);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n2);
    changed = 0;
    for (int i = 0; i < p.contacts; ++i) {
        const int n = 2 * i, tt = n + 1;
        const double Wnn = p.W.coeff(n, n), mu = p.mu[i];
        const double rho = Wnn > 0.0 ? 1.0 / Wnn : 1.0;
        const double zn = r[n] - rho * u[n], zt = r[tt] - rho * u[tt];
        const int s = zn <= 0.0 ? 0 : (std::abs(zt) <= mu * zn ? 1 : (zt > 0.0 ? 2 : 3));  // open, stick, r_t=+μr_n, r_t=−μr_n
        changed += s != status[i];
        status[i] = s;
        auto copy_row = [&](int row) {
            const double d = std::max(std::abs(p.W.coeff(row, row)), 1e-300);
            for (RowMatrix::InnerIterator it(p.W, row); it; ++it) t.emplace_back(row, static_cast<int>(it.col()), it.value());
            t.emplace_back(row, row, eps * d);  // proximal term
            b[row] = -q[row] + eps * d * r[row];
        };
        if (s == 0) {
            t.emplace_back(n, n, 1.0);
            t.emplace_back(tt, tt, 1.0);
        } else if (s == 1) {
            copy_row(n);
            copy_row(tt);
        } else {
            copy_row(n);
            t.emplace_back(tt, tt, 1.0);
            t.emplace_back(tt, n, s == 2 ? -mu : mu);  // r_t ∓ μ r_n = 0
        }
    }
    Eigen::SparseMatrix<double> A(n2, n2);
    A.setFromTriplets(t.begin(), t.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.analyzePattern(A);
    lu.factorize(A);
    if (lu.info() != Eigen::Success) return false;
    Eigen::VectorXd x = lu.solve(b);
    if (lu.info() != Eigen::Success || !x.allFinite()) return false;
    r = x;
    return true;
}

}  // namespace fc2d

/// Solves the problem from the initial guess r (size 2 nc, or empty for zero);
/// r is the solution on return (in the problem's own scale).
template <class Solver>
Fc2dReport solve_fc2d(const Fc2dProblem& p, Eigen::VectorXd& r, const Fc2dSettings& s = {}) {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    require(s.tolerance > 0.0 && s.max_iterations >= 1 && s.check_every >= 1, "fc2d: invalid solver settings");
    Fc2dReport rep;
    rep.solver = Solver::name;
    const int n2 = 2 * p.contacts;
    const double qnorm = p.q.norm();
    const double scale = qnorm > 0.0 ? qnorm : 1.0;
    const Eigen::VectorXd q = p.q / scale;
    if (r.size() != n2) r = Eigen::VectorXd::Zero(n2);
    Eigen::VectorXd x = r / scale, u, best = x;
    for (int i = 0; i < p.contacts; ++i)
        require(p.W.coeff(2 * i, 2 * i) > 0.0,
                fmt::format("fc2d: W_nn of contact {} is {}, not positive: the local problem has no solution", i,
                            p.W.coeff(2 * i, 2 * i)));
    double err = fc2d::natural_map_norm(p, q, x, u), best_err = err;
    bool newton = Solver::newton_polish;
    std::vector<int> status(p.contacts, -1);
    int newton_steps = 0, rejected = 0;
    long k = 0;
    while (k < s.max_iterations && best_err > s.tolerance) {
        if (newton && best_err <= s.newton_from && newton_steps < s.max_newton && rejected < 3) {
            Eigen::VectorXd trial = best;
            long changed = 0;
            ++newton_steps;
            ++k;
            if (fc2d::newton_step(p, q, trial, status, changed, 1e-10)) {
                const double e = fc2d::natural_map_norm(p, q, trial, u);
                if (std::isfinite(e) && e < best_err) {
                    best = trial, best_err = e, x = trial;
                    rejected = 0;
                    continue;
                }
            }
            ++rejected;  // no progress: back to sweeps from the best iterate
            x = best;
        }
        for (int j = 0; j < s.check_every && k < s.max_iterations; ++j, ++k) fc2d::nlgs_sweep(p, q, x);
        err = fc2d::natural_map_norm(p, q, x, u);
        if (!std::isfinite(err)) {
            rep.message = fmt::format("the iterates diverged (error {} after {} sweeps)", err, k);
            break;
        }
        if (err < best_err) {
            best = x, best_err = err;
            rejected = std::max(0, rejected - 1);
        }
    }
    r = best * scale;
    rep.iterations = k;
    rep.relative_error = best_err;
    rep.error = qnorm > DBL_EPSILON ? best_err : best_err * scale;
    rep.converged = best_err <= s.tolerance;
    if (!rep.converged && rep.message.empty())
        rep.message = fmt::format("not converged: relative error {:.3g} after {} iterations (tolerance {:.3g})",
                                  best_err, k, s.tolerance);
    rep.seconds = std::chrono::duration<double>(clock::now() - t0).count();
    return rep;
}

}  // namespace gouge
