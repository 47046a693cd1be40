#include "safety/qp_solver.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace formsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The rotation (c, s) that turns (a, b) into (hypot(a, b), 0); identity for (0, 0).
struct Givens {
  double c = 1.0, s = 0.0, h = 0.0;
};
Givens givens(double a, double b) {
  const double h = std::hypot(a, b);
  if (h == 0.0) return {1.0, 0.0, 0.0};
  return {a / h, b / h, h};
}

}  // namespace

void DenseQpSolver::reserve(Eigen::Index n, Eigen::Index m) {
  if (lambda_.size() < m) lambda_.resize(m);
  active_.reserve(static_cast<std::size_t>(n + 1));
  if (L_.rows() != n) {
    L_.resize(n, n);
    J_.resize(n, n);
    R_.resize(n, n);
    x_.resize(n);
    d_.resize(n);
    z_.resize(n);
    r_.resize(n);
    u_.resize(n);
    np_.resize(n);
  }
}

// Internally the constraints are Goldfarb and Idnani's n_i' x >= c_i with n_i = -A_i', c_i = -b_i,
// so their multipliers u are lambda's entries.
QpResult DenseQpSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
                              const Eigen::Ref<const Eigen::VectorXd>& g,
                              const Eigen::Ref<const Eigen::MatrixXd>& A,
                              const Eigen::Ref<const Eigen::VectorXd>& b) {
  const Eigen::Index n = H.rows();
  const Eigen::Index m = A.rows();
  QpResult result;
  reserve(n, m);
  m_ = m;
  active_.clear();
  lambda_.head(m).setZero();

  // H = L L'. A semi-definite H can pass Cholesky with a tiny pivot; refuse what is not clearly
  // positive definite relative to H's scale.
  L_ = H;
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(L_);
  const double scale = H.diagonal().cwiseAbs().maxCoeff();
  if (llt.info() != Eigen::Success || !(scale > 0.0) ||
      L_.diagonal().cwiseAbs2().minCoeff() <= 1e-14 * scale) {
    result.status = QpResult::Status::kNotConvex;
    x_.setZero();
    return result;
  }
  // J = L^-T, the unconstrained minimum x = -H^-1 g.
  J_.setIdentity();
  llt.matrixU().solveInPlace(J_);
  x_ = llt.solve(-g);
  R_.setZero();

  const int max_iterations =
      options_.max_iterations > 0 ? options_.max_iterations : static_cast<int>(3 * (m + n) + 10);
  int q = 0;  // active constraints
  for (;;) {
    // Step 1: the most violated inactive constraint, relative to its scale.
    int p = -1;
    double worst = options_.feasibility_tolerance;
    for (Eigen::Index i = 0; i < m; ++i) {
      if (std::find(active_.begin(), active_.end(), static_cast<int>(i)) != active_.end()) continue;
      const double viol = A.row(i).dot(x_) - b(i);
      const double rel = viol / (1.0 + std::abs(b(i)) + A.row(i).cwiseAbs().sum());
      if (rel > worst) {
        worst = rel;
        p = static_cast<int>(i);
      }
    }
    if (p < 0) break;
    np_ = -A.row(p).transpose();
    double u_plus = 0.0;
    // Step 2: move towards satisfying p, dropping active constraints whose multipliers reach 0.
    for (;;) {
      if (++result.iterations > max_iterations) {
        result.status = QpResult::Status::kMaxIterations;
        return result;
      }
      d_.noalias() = J_.transpose() * np_;
      const Eigen::Index free = n - q;
      z_.noalias() = J_.rightCols(free) * d_.tail(free);
      if (q > 0)
        r_.head(q) = R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solve(d_.head(q));
      double t1 = kInf;
      int k = -1;
      for (int j = 0; j < q; ++j)
        if (r_(j) > 0.0 && u_(j) / r_(j) < t1) {
          t1 = u_(j) / r_(j);
          k = j;
        }
      // z' n_p = |d_free|^2 >= 0: zero when n_p lies in the span of the active normals.
      const double zn = d_.tail(free).squaredNorm();
      const double c_p = b(p) - A.row(p).dot(x_);  // < 0 while p is violated
      const double t2 = zn > options_.zero_tolerance * d_.squaredNorm() ? -c_p / zn : kInf;
      if (t1 == kInf && t2 == kInf) {
        result.status = QpResult::Status::kInfeasible;
        return result;
      }
      if (t2 == kInf) {  // dual step only: p is dependent on the active set
        u_.head(q) -= t1 * r_.head(q);
        u_plus += t1;
        dropConstraint(k, q);
        --q;
        continue;
      }
      const double t = std::min(t1, t2);
      x_ += t * z_;
      u_.head(q) -= t * r_.head(q);
      u_plus += t;
      if (t2 <= t1) {
        addConstraint(q);
        u_(q) = u_plus;
        active_.push_back(p);
        ++q;
        break;
      }
      dropConstraint(k, q);
      --q;
    }
  }
  for (int j = 0; j < q; ++j) lambda_(active_[static_cast<std::size_t>(j)]) = std::max(0.0, u_(j));
  objective_ = 0.5 * x_.dot(H * x_) + g.dot(x_);
  result.status = QpResult::Status::kOptimal;
  return result;
}

// d = J' n_p; rotates J's columns q..n-1 so that J' n_p has zeros below row q, whose entries
// become R's new column q.
void DenseQpSolver::addConstraint(int q) {
  const Eigen::Index n = J_.rows();
  for (Eigen::Index j = n - 1; j > q; --j) {
    const Givens G = givens(d_(j - 1), d_(j));
    if (G.h == 0.0) continue;
    d_(j - 1) = G.h;
    d_(j) = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double a = J_(i, j - 1), c = J_(i, j);
      J_(i, j - 1) = G.c * a + G.s * c;
      J_(i, j) = -G.s * a + G.c * c;
    }
  }
  R_.col(q).head(q + 1) = d_.head(q + 1);
}

// Removes active constraint k of q: R loses column k and is made triangular again by rotations
// of rows (j, j + 1), applied to J's columns too.
void DenseQpSolver::dropConstraint(int k, int q) {
  const Eigen::Index n = J_.rows();
  for (int j = k; j + 1 < q; ++j) {
    R_.col(j).head(q) = R_.col(j + 1).head(q);
    u_(j) = u_(j + 1);
  }
  R_.col(q - 1).setZero();
  active_.erase(active_.begin() + k);
  for (int j = k; j + 1 < q; ++j) {
    const Givens G = givens(R_(j, j), R_(j + 1, j));
    if (G.h == 0.0) continue;
    for (int c = j; c + 1 < q; ++c) {
      const double a = R_(j, c), bb = R_(j + 1, c);
      R_(j, c) = G.c * a + G.s * bb;
      R_(j + 1, c) = -G.s * a + G.c * bb;
    }
    R_(j + 1, j) = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double a = J_(i, j), c = J_(i, j + 1);
      J_(i, j) = G.c * a + G.s * c;
      J_(i, j + 1) = -G.s * a + G.c * c;
    }
  }
  R_.row(q - 1).setZero();
}

}  // namespace formsim
