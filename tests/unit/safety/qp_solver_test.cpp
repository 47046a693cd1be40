// The dense QP solver against the KKT conditions on random problems, against brute force in 2-D,
// and on infeasible and degenerate problems.
#include "safety/qp_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "core/random.hpp"

namespace formsim {
namespace {

using Status = QpResult::Status;

Eigen::MatrixXd randomMatrix(RandomStream& rng, Eigen::Index rows, Eigen::Index cols) {
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) M(i, j) = rng.uniform(-1.0, 1.0);
  return M;
}

Eigen::VectorXd randomVector(RandomStream& rng, Eigen::Index n) { return randomMatrix(rng, n, 1); }

// Positive definite with a condition number up to ~1e3.
Eigen::MatrixXd randomSpd(RandomStream& rng, Eigen::Index n) {
  const Eigen::MatrixXd M = randomMatrix(rng, n, n);
  return M * M.transpose() + 1e-2 * Eigen::MatrixXd::Identity(n, n);
}

struct Kkt {
  double stationarity, primal, dual, complementarity;
};

Kkt kkt(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& A,
        const Eigen::VectorXd& b, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda) {
  Kkt k{};
  k.stationarity = (H * x + g + A.transpose() * lambda).cwiseAbs().maxCoeff();
  if (A.rows() == 0) return k;
  const Eigen::VectorXd slack = A * x - b;
  k.primal = std::max(0.0, slack.maxCoeff());
  k.dual = std::max(0.0, -lambda.minCoeff());
  k.complementarity = lambda.cwiseProduct(slack).cwiseAbs().maxCoeff();
  return k;
}

TEST(QpSolver, RandomFeasibleProblemsSatisfyKkt) {
  RandomStream rng(20261223);
  DenseQpSolver solver;
  int with_active = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Index n = 1 + static_cast<Eigen::Index>(rng.below(6));
    const Eigen::Index m = static_cast<Eigen::Index>(rng.below(20));
    const Eigen::MatrixXd H = randomSpd(rng, n);
    const Eigen::VectorXd g = 3.0 * randomVector(rng, n);
    const Eigen::MatrixXd A = randomMatrix(rng, m, n);
    // Feasible by construction: a random point with random slack.
    const Eigen::VectorXd x0 = randomVector(rng, n);
    Eigen::VectorXd b = A * x0;
    for (Eigen::Index i = 0; i < m; ++i) b(i) += rng.uniform(0.0, 0.5);
    const QpResult res = solver.solve(H, g, A, b);
    ASSERT_EQ(res.status, Status::kOptimal) << "trial " << trial;
    const Eigen::VectorXd lambda = solver.lambda();
    const Kkt k = kkt(H, g, A, b, solver.x(), lambda);
    const double tol = 1e-8 * (1.0 + g.cwiseAbs().maxCoeff());
    EXPECT_LT(k.stationarity, tol) << "trial " << trial;
    EXPECT_LT(k.primal, 1e-9) << "trial " << trial;
    EXPECT_LE(k.dual, 0.0) << "trial " << trial;
    EXPECT_LT(k.complementarity, 1e-9) << "trial " << trial;
    EXPECT_NEAR(solver.objective(), 0.5 * solver.x().dot(H * solver.x()) + g.dot(solver.x()),
                1e-12 * (1.0 + std::abs(solver.objective())));
    with_active += !solver.active().empty();
  }
  EXPECT_GT(with_active, 1000);  // the set exercises the active-set steps, not only x = -H^-1 g
}

// Every active set of at most two rows in 2-D: the KKT point of each, kept when feasible with
// non-negative multipliers; a strictly convex QP has exactly one such point, the solution.
Eigen::Vector2d bruteForce2d(const Eigen::Matrix2d& H, const Eigen::Vector2d& g,
                             const Eigen::MatrixXd& A, const Eigen::VectorXd& b, bool& found) {
  const Eigen::Index m = A.rows();
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d best_x = Eigen::Vector2d::Zero();
  auto consider = [&](const std::vector<Eigen::Index>& set) {
    const Eigen::Index k = static_cast<Eigen::Index>(set.size());
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(2 + k, 2 + k);
    Eigen::VectorXd rhs(2 + k);
    K.topLeftCorner(2, 2) = H;
    rhs.head(2) = -g;
    for (Eigen::Index j = 0; j < k; ++j) {
      K.block(0, 2 + j, 2, 1) = A.row(set[static_cast<std::size_t>(j)]).transpose();
      K.block(2 + j, 0, 1, 2) = A.row(set[static_cast<std::size_t>(j)]);
      rhs(2 + j) = b(set[static_cast<std::size_t>(j)]);
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
    if (!lu.isInvertible()) return;
    const Eigen::VectorXd s = lu.solve(rhs);
    const Eigen::Vector2d x = s.head(2);
    if (k > 0 && s.tail(k).minCoeff() < -1e-12) return;
    if (m > 0 && (A * x - b).maxCoeff() > 1e-10) return;
    const double f = 0.5 * x.dot(H * x) + g.dot(x);
    if (f < best) {
      best = f;
      best_x = x;
    }
  };
  consider({});
  for (Eigen::Index i = 0; i < m; ++i) {
    consider({i});
    for (Eigen::Index j = i + 1; j < m; ++j) consider({i, j});
  }
  found = best < std::numeric_limits<double>::infinity();
  return best_x;
}

TEST(QpSolver, MatchesBruteForceIn2d) {
  RandomStream rng(7);
  DenseQpSolver solver;
  int infeasible = 0, feasible = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Eigen::Matrix2d H = randomSpd(rng, 2);
    const Eigen::Vector2d g = 2.0 * randomVector(rng, 2);
    const Eigen::Index m = static_cast<Eigen::Index>(rng.below(9));
    const Eigen::MatrixXd A = randomMatrix(rng, m, 2);
    const Eigen::VectorXd b = randomVector(rng, m);  // sometimes infeasible
    bool found = false;
    const Eigen::Vector2d expected = bruteForce2d(H, g, A, b, found);
    const QpResult res = solver.solve(H, g, A, b);
    if (!found) {
      EXPECT_EQ(res.status, Status::kInfeasible) << "trial " << trial;
      ++infeasible;
      continue;
    }
    ++feasible;
    ASSERT_EQ(res.status, Status::kOptimal) << "trial " << trial;
    EXPECT_NEAR(solver.x()(0), expected(0), 1e-8) << "trial " << trial;
    EXPECT_NEAR(solver.x()(1), expected(1), 1e-8) << "trial " << trial;
  }
  EXPECT_GT(infeasible, 50);
  EXPECT_GT(feasible, 1000);
}

// No feasible point of a grid around the solution has a lower objective.
TEST(QpSolver, NoGridPointBeatsTheSolutionIn2d) {
  RandomStream rng(11);
  DenseQpSolver solver;
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Matrix2d H = randomSpd(rng, 2);
    const Eigen::Vector2d g = 2.0 * randomVector(rng, 2);
    const Eigen::MatrixXd A = randomMatrix(rng, 5, 2);
    const Eigen::VectorXd b = A * randomVector(rng, 2) + 0.2 * Eigen::VectorXd::Ones(5);
    ASSERT_EQ(solver.solve(H, g, A, b).status, Status::kOptimal);
    const double f = solver.objective();
    const Eigen::Vector2d x = solver.x();
    for (int i = -100; i <= 100; ++i)
      for (int j = -100; j <= 100; ++j) {
        const Eigen::Vector2d y = x + 0.01 * Eigen::Vector2d(i, j);
        if ((A * y - b).maxCoeff() > 0.0) continue;
        ASSERT_GE(0.5 * y.dot(H * y) + g.dot(y), f - 1e-12) << "trial " << trial;
      }
  }
}

TEST(QpSolver, DetectsInfeasibleProblems) {
  DenseQpSolver solver;
  const Eigen::Matrix2d H = Eigen::Matrix2d::Identity();
  const Eigen::Vector2d g(0.3, -0.2);
  // x <= -1 and x >= 1.
  Eigen::MatrixXd A(2, 2);
  A << 1, 0, -1, 0;
  Eigen::VectorXd b(2);
  b << -1, -1;
  EXPECT_EQ(solver.solve(H, g, A, b).status, Status::kInfeasible);
  // A triangle's three half-planes turned outwards: each pair is feasible, all three not.
  Eigen::MatrixXd T(3, 2);
  T << -1, 0, 0, -1, 1, 1;
  Eigen::VectorXd c(3);
  c << -1, -1, 1;  // x >= 1, y >= 1, x + y <= 1
  EXPECT_EQ(solver.solve(H, g, T, c).status, Status::kInfeasible);
  for (int drop = 0; drop < 3; ++drop) {
    Eigen::MatrixXd T2(2, 2);
    Eigen::VectorXd c2(2);
    for (int i = 0, k = 0; i < 3; ++i)
      if (i != drop) {
        T2.row(k) = T.row(i);
        c2(k++) = c(i);
      }
    EXPECT_EQ(solver.solve(H, g, T2, c2).status, Status::kOptimal) << drop;
  }
  // In 5-D among random feasible rows, a contradictory pair.
  RandomStream rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::MatrixXd H5 = randomSpd(rng, 5);
    Eigen::MatrixXd A5 = randomMatrix(rng, 12, 5);
    Eigen::VectorXd b5 = A5 * randomVector(rng, 5) + Eigen::VectorXd::Constant(12, 0.1);
    A5.row(11) = -A5.row(3);
    b5(11) = -b5(3) - 1e-3;
    EXPECT_EQ(solver.solve(H5, randomVector(rng, 5), A5, b5).status, Status::kInfeasible) << trial;
  }
}

TEST(QpSolver, DegenerateConstraints) {
  DenseQpSolver solver;
  const Eigen::Matrix2d H = Eigen::Matrix2d::Identity();
  const Eigen::Vector2d g(-2.0, -2.0);  // unconstrained minimum (2, 2)
  // No constraints at all.
  EXPECT_EQ(solver.solve(H, g, Eigen::MatrixXd(0, 2), Eigen::VectorXd(0)).status, Status::kOptimal);
  EXPECT_NEAR((solver.x() - Eigen::Vector2d(2, 2)).norm(), 0.0, 1e-15);
  // The same constraint three times (once scaled): x + y <= 1 -> (0.5, 0.5).
  Eigen::MatrixXd A(3, 2);
  A << 1, 1, 1, 1, 2, 2;
  Eigen::VectorXd b(3);
  b << 1, 1, 2;
  ASSERT_EQ(solver.solve(H, g, A, b).status, Status::kOptimal);
  EXPECT_NEAR((solver.x() - Eigen::Vector2d(0.5, 0.5)).norm(), 0.0, 1e-12);
  Eigen::VectorXd lambda = solver.lambda();
  EXPECT_LT(kkt(H, g, A, b, solver.x(), lambda).stationarity, 1e-12);
  // Zero rows: harmless with b >= 0, infeasible with b < 0.
  Eigen::MatrixXd Z(2, 2);
  Z << 0, 0, 1, 0;
  Eigen::VectorXd bz(2);
  bz << 0.0, 1.0;
  ASSERT_EQ(solver.solve(H, g, Z, bz).status, Status::kOptimal);
  EXPECT_NEAR((solver.x() - Eigen::Vector2d(1, 2)).norm(), 0.0, 1e-12);
  bz(0) = -1e-3;
  EXPECT_EQ(solver.solve(H, g, Z, bz).status, Status::kInfeasible);
  // Three lines through the solution (more active rows than variables).
  Eigen::MatrixXd V(3, 2);
  V << 1, 0, 0, 1, 1, 1;
  Eigen::VectorXd bv(3);
  bv << 1, 1, 2;
  ASSERT_EQ(solver.solve(H, g, V, bv).status, Status::kOptimal);
  EXPECT_NEAR((solver.x() - Eigen::Vector2d(1, 1)).norm(), 0.0, 1e-12);
  lambda = solver.lambda();
  const Kkt k = kkt(H, g, V, bv, solver.x(), lambda);
  EXPECT_LT(k.stationarity, 1e-12);
  EXPECT_LE(k.dual, 0.0);
  // A constraint satisfied with equality at the unconstrained minimum.
  Eigen::MatrixXd E(1, 2);
  E << 1, 0;
  Eigen::VectorXd be(1);
  be << 2.0;
  ASSERT_EQ(solver.solve(H, g, E, be).status, Status::kOptimal);
  EXPECT_NEAR((solver.x() - Eigen::Vector2d(2, 2)).norm(), 0.0, 1e-12);
}

TEST(QpSolver, RefusesANonConvexObjective) {
  DenseQpSolver solver;
  Eigen::Matrix2d H;
  H << 1, 0, 0, -1;
  EXPECT_EQ(
      solver.solve(H, Eigen::Vector2d::Zero(), Eigen::MatrixXd(0, 2), Eigen::VectorXd(0)).status,
      Status::kNotConvex);
  H << 1, 1, 1, 1;  // semi-definite
  EXPECT_EQ(
      solver.solve(H, Eigen::Vector2d::Zero(), Eigen::MatrixXd(0, 2), Eigen::VectorXd(0)).status,
      Status::kNotConvex);
}

TEST(QpSolver, IsDeterministic) {
  RandomStream rng(5);
  const Eigen::MatrixXd H = randomSpd(rng, 4);
  const Eigen::VectorXd g = randomVector(rng, 4);
  const Eigen::MatrixXd A = randomMatrix(rng, 10, 4);
  const Eigen::VectorXd b = randomVector(rng, 10) + Eigen::VectorXd::Constant(10, 0.3);
  DenseQpSolver a, c;
  a.solve(H, g, A, b);
  const Eigen::VectorXd first = a.x();
  c.solve(H, g, A, b);
  a.solve(H, g, A, b);  // a reused solver too
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(first(i), c.x()(i));
    EXPECT_EQ(first(i), a.x()(i));
  }
}

}  // namespace
}  // namespace formsim
