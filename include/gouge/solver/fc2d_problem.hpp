#pragma once
// A 2D frictional contact problem, Siconos's FrictionContactProblem in two
// dimensions (Acary & Brogliato, Numerical Methods for Nonsmooth Dynamical
// Systems, 2008):
//
//   find r, u ∈ R^(2 nc) with u = W r + q and, per contact i,
//   (u_n, u_t) = (u[2i], u[2i+1]), (r_n, r_t) = (r[2i], r[2i+1]) obeying
//   Signorini–Coulomb with coefficient μ_i.
//
// Solved by solver/fc2d_solvers.hpp, assembled from a gouge step by
// solver/fc2d_assembly.hpp, read and written in Siconos's text format by
// io/fc2d_problem.hpp.
#include <Eigen/Sparse>

namespace gouge {

/// One 2D frictional contact problem.
struct Fc2dProblem {
    int contacts = 0;                                  ///< nc
    Eigen::SparseMatrix<double, Eigen::RowMajor> W;    ///< 2 nc × 2 nc
    Eigen::VectorXd q;                                 ///< 2 nc
    Eigen::VectorXd mu;                                ///< nc
    int storage = 1;                                   ///< storage type of the file read
};

}  // namespace gouge
