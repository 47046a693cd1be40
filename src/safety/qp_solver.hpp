// A small dense convex QP solver: min 1/2 x'Hx + g'x subject to A x <= b, H symmetric positive
// definite. Debian packages no such solver (no OSQP, qpOASES or quadprog), and the safety filter
// solves one of a few variables and a few dozen rows per robot per tick, where a dense dual
// active-set method is exact and fast.
//
// The method is Goldfarb & Idnani's dual active-set algorithm (Math. Programming 27, 1983): it
// starts at the unconstrained minimum -H^-1 g, which is dual feasible, and adds the most violated
// constraint at each major step, dropping active ones whose multiplier would turn negative. The
// objective rises monotonically, so no cycling; a violated constraint that no step can satisfy
// (a zero primal and dual direction) proves the problem infeasible. The active set is kept as
// J = L^-T Q and an upper-triangular R (H = L L', L^-1 N = Q R for the active normals N), updated
// by Givens rotations as constraints enter and leave.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace formsim {

struct QpResult {
  enum class Status {
    kOptimal,        ///< x and lambda satisfy the KKT conditions
    kInfeasible,     ///< no x satisfies A x <= b (x is the last iterate, not a solution)
    kNotConvex,      ///< H is not positive definite (its Cholesky factor failed)
    kMaxIterations,  ///< the iteration cap was hit (should not happen; guards a bug)
  };
  Status status = Status::kOptimal;
  int iterations = 0;  ///< constraints added plus dropped
};

class DenseQpSolver {
 public:
  struct Options {
    /// A constraint counts as violated when a_i x - b_i exceeds this times (1 + |b_i| + |a_i|).
    double feasibility_tolerance = 1e-10;
    /// Directions shorter than this (relative) count as zero: the step is dual only.
    double zero_tolerance = 1e-12;
    int max_iterations = 0;  ///< 0: 3 (m + n) + 10
  };

  DenseQpSolver() = default;
  explicit DenseQpSolver(const Options& o) : options_(o) {}

  /// Solves the problem; A has n columns (zero rows: no constraints). Allocates only when a
  /// problem is larger than every earlier one.
  QpResult solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
                 const Eigen::Ref<const Eigen::VectorXd>& g,
                 const Eigen::Ref<const Eigen::MatrixXd>& A,
                 const Eigen::Ref<const Eigen::VectorXd>& b);

  /// Makes room for problems of up to n variables and m rows, so that solving them allocates
  /// nothing.
  void reserve(Eigen::Index n, Eigen::Index m);

  /// The solution (or last iterate) of the last solve, n values.
  const Eigen::VectorXd& x() const { return x_; }
  /// One multiplier per row of A (0 for the inactive ones): H x + g + A' lambda = 0.
  Eigen::Ref<const Eigen::VectorXd> lambda() const { return lambda_.head(m_); }
  /// The rows active at the solution, in the order they entered.
  const std::vector<int>& active() const { return active_; }
  double objective() const { return objective_; }

 private:
  void addConstraint(int q);
  void dropConstraint(int k, int q);

  Options options_;
  Eigen::MatrixXd L_, J_, R_;
  Eigen::VectorXd x_, lambda_, u_, d_, z_, r_, np_;
  Eigen::Index m_ = 0;
  std::vector<int> active_;
  double objective_ = 0.0;
};

}  // namespace formsim
