#include "localization/particle_filter.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/union_find.hpp"

namespace formsim {

void systematicResample(std::span<const double> weights, double u, std::span<std::size_t> out) {
  const std::size_t n = out.size(), m = weights.size();
  if (n == 0 || m == 0) return;
  std::size_t i = 0;
  double cum = weights[0];
  const double step = 1.0 / static_cast<double>(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double target = (u + static_cast<double>(j)) * step;
    // Advance to the particle whose interval [cum - w_i, cum) holds the target; the bound on i
    // absorbs a total weight a rounding error below 1.
    while (target >= cum && i + 1 < m) cum += weights[++i];
    out[j] = i;
  }
}

FreeSpaceSampler::FreeSpaceSampler(const OccupancyMap& map)
    : res_(map.resolution), origin_(map.origin), width_(map.width) {
  for (std::size_t i = 0; i < map.cells.size(); ++i) {
    if (map.cells[i] == OccupancyMap::kFree) free_.push_back(static_cast<std::uint32_t>(i));
  }
  if (free_.empty()) throw std::invalid_argument("FreeSpaceSampler: the map has no free cell");
}

Pose2 FreeSpaceSampler::sample(RandomStream& rng) const {
  const std::uint32_t c = free_[rng.below(free_.size())];
  const double mx = (static_cast<double>(c % width_) + rng.uniform()) * res_;
  const double my = (static_cast<double>(c / width_) + rng.uniform()) * res_;
  const Vec2 w = origin_.position() + rotate(Vec2{mx, my}, origin_.theta);
  return {w.x(), w.y(), rng.uniform(-std::numbers::pi, std::numbers::pi)};
}

ParticleFilter::ParticleFilter(const FilterParams& params)
    : params_(params), z_(inverseNormalCdf(params.pf_z)) {
  if (params_.min_particles < 1 || params_.max_particles < params_.min_particles) {
    throw std::invalid_argument("ParticleFilter: need 1 <= min_particles <= max_particles");
  }
  const std::size_t n = params_.max_particles;
  particles_.reserve(n);
  scratch_.reserve(n);
  likelihood_.resize(n);
  weights_.resize(n);
  picks_.resize(n);
  bins_.reserve(n);
  bin_of_.resize(n);
  parent_.resize(n);
  cluster_of_root_.resize(n);
  hypotheses_.reserve(n);
  acc_.reserve(n);
  cos_.resize(n);
  sin_.resize(n);
  bin_seen_.resize(n);
}

void ParticleFilter::updateHeadings() {
  if (headings_valid_) return;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    // One load of theta: the store to cos_ could alias it otherwise, and the compiler would
    // not pair the two calls into one sincos.
    const double theta = particles_[i].pose.theta;
    cos_[i] = std::cos(theta);
    sin_[i] = std::sin(theta);
  }
  headings_valid_ = true;
}

void ParticleFilter::initGaussian(const Pose2& mean, const Eigen::Matrix3d& cov,
                                  RandomStream& rng) {
  // x = mean + V sqrt(D) n, n standard normal: correct also for a singular covariance.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (cov + cov.transpose()));
  const Eigen::Matrix3d a =
      eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  const std::size_t n = params_.max_particles;
  particles_.resize(n);
  for (Particle& p : particles_) {
    const Eigen::Vector3d z(rng.normal(), rng.normal(), rng.normal());
    const Eigen::Vector3d d = a * z;
    p.pose = {mean.x + d.x(), mean.y + d.y(), wrapAngle(mean.theta + d.z())};
    p.weight = 1.0 / static_cast<double>(n);
  }
  headings_valid_ = bins_valid_ = false;
  resetAverages();
  computeEstimate();
}

void ParticleFilter::initUniform(const FreeSpaceSampler& free, RandomStream& rng) {
  const std::size_t n = params_.max_particles;
  particles_.resize(n);
  for (Particle& p : particles_) {
    p.pose = free.sample(rng);
    p.weight = 1.0 / static_cast<double>(n);
  }
  headings_valid_ = bins_valid_ = false;
  resetAverages();
  computeEstimate();
}

void ParticleFilter::applyLogLikelihoods(double avg_exponent) {
  const std::size_t n = particles_.size();
  if (n == 0) return;
  double lmax = -std::numeric_limits<double>::infinity();
  bool nan = false;
  for (std::size_t i = 0; i < n; ++i) {
    lmax = std::max(lmax, likelihood_[i]);
    nan |= std::isnan(likelihood_[i]);
  }
  if (!std::isfinite(lmax)) {
    // Every particle impossible: start over from equal weights; the belief explains nothing.
    for (Particle& p : particles_) p.weight = 1.0 / static_cast<double>(n);
    updateAverages(0.0);
    return;
  }
  // With recovery off the averages are frozen after their first sample: w += 0 (w_avg - w)
  // leaves w as it is whenever w and w_avg are finite, so w_avg need not be summed (one exp per
  // particle less). It is finite when no log p is NaN, every weight is in [0, 1] (summing to
  // about 1) and e lmax <= 700, so that every term is at most e^700; otherwise it is summed.
  bool frozen = params_.alpha_slow == 0.0 && params_.alpha_fast == 0.0 && avg_samples_ >= 1 &&
                std::isfinite(w_slow_) && std::isfinite(w_fast_) && !nan &&
                avg_exponent * lmax <= 700.0;
  for (std::size_t i = 0; frozen && i < n; ++i) {
    frozen = particles_[i].weight >= 0.0 && particles_[i].weight <= 1.0;
  }
  double total = 0.0, w_avg = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    Particle& p = particles_[i];
    // w_avg: the mean raw measurement likelihood under the predicted belief, each p_i taken
    // per beam (p_i^e, the geometric mean of its beams) so it stays O(1) for any beam count.
    // This averages over every particle, the ones injected at the last resampling included
    // (table 8.3); nav2 sums p / N instead, which jumps whenever KLD changes N.
    if (!frozen) w_avg += p.weight * std::exp(avg_exponent * likelihood_[i]);
    // New weight, shifted by exp(-lmax) so nothing underflows.
    p.weight *= std::exp(likelihood_[i] - lmax);
    total += p.weight;
  }
  for (Particle& p : particles_) p.weight /= total;
  // Frozen: any finite w_avg gives the same w_slow and w_fast; 0 stands for the unsummed one.
  updateAverages(w_avg);
}

void ParticleFilter::updateAverages(double w_avg) {
  // Bias-corrected exponential averages: the gain alpha / (1 - (1 - alpha)^k) at the k-th
  // sample is 1 at the first (w = the first w_avg, as nav2), ~1/k while k << 1/alpha (the
  // running mean) and alpha later (Probabilistic Robotics table 8.3). Seeding a plain average
  // with the first w_avg instead lets that one sample - the likelihood of the initial, still
  // unconverged belief - dominate w_slow for ~1/alpha_slow = 1000 updates.
  ++avg_samples_;
  decay_slow_ *= 1.0 - params_.alpha_slow;
  decay_fast_ *= 1.0 - params_.alpha_fast;
  const auto gain = [this](double alpha, double decay) {
    if (avg_samples_ == 1) return 1.0;
    return alpha > 0.0 ? alpha / (1.0 - decay) : 0.0;  // alpha 0: recovery off
  };
  w_slow_ += gain(params_.alpha_slow, decay_slow_) * (w_avg - w_slow_);
  w_fast_ += gain(params_.alpha_fast, decay_fast_) * (w_avg - w_fast_);
}

double ParticleFilter::recoveryProbability() const {
  if (params_.alpha_slow <= 0.0 || params_.alpha_fast <= 0.0 || w_slow_ <= 0.0) return 0.0;
  return std::max(0.0, 1.0 - w_fast_ / w_slow_);
}

void ParticleFilter::resample(const FreeSpaceSampler& free, RandomStream& rng) {
  const std::size_t m = particles_.size();
  if (m == 0) return;
  for (std::size_t i = 0; i < m; ++i) weights_[i] = particles_[i].weight;
  const std::span<const double> w(weights_.data(), m);
  const double w_diff = recoveryProbability();

  std::size_t n = params_.min_particles;
  for (int iter = 0;; ++iter) {
    // Draw n particles: a Bernoulli(w_diff) count of them uniform, the rest systematic.
    std::size_t n_rand = 0;
    if (w_diff > 0.0) {
      for (std::size_t j = 0; j < n; ++j) n_rand += rng.bernoulli(w_diff) ? 1 : 0;
    }
    const std::size_t n_sys = n - n_rand;
    systematicResample(w, rng.uniform(), std::span<std::size_t>(picks_.data(), n_sys));
    scratch_.resize(n);
    for (std::size_t j = 0; j < n_sys; ++j) scratch_[j] = particles_[picks_[j]];
    for (std::size_t j = n_sys; j < n; ++j) scratch_[j].pose = free.sample(rng);
    // KLD: the bins the new set occupies decide how many particles it should have. A copy
    // sits in its original's bin, so with the bins of computeEstimate() at hand and no uniform
    // draws, counting the distinct bin ids of the picks gives the same count as hashing.
    std::size_t occupied = 0;
    if (bins_valid_ && n_rand == 0) {
      if (++bin_stamp_ == 0) {  // the stamp wrapped: forget every old mark
        std::fill(bin_seen_.begin(), bin_seen_.end(), 0u);
        bin_stamp_ = 1;
      }
      for (std::size_t j = 0; j < n; ++j) {
        const auto b = static_cast<std::size_t>(bin_of_[picks_[j]]);
        occupied += bin_seen_[b] != bin_stamp_ ? 1 : 0;
        bin_seen_[b] = bin_stamp_;
      }
    } else {
      bins_valid_ = false;  // bins_ now holds the new set's bins, bin_of_ the old ids
      bins_.clear();
      for (std::size_t j = 0; j < n; ++j) bins_.insert(PoseBin::of(scratch_[j].pose).key());
      occupied = bins_.size();
    }
    const double bound = kldBound(occupied, params_.pf_err, z_);
    const std::size_t want = std::clamp(static_cast<std::size_t>(std::ceil(bound)),
                                        params_.min_particles, params_.max_particles);
    // Accept when large enough; the count only grows, so this ends within a few passes.
    if (want <= n || iter >= 8) break;
    n = want;
  }
  for (Particle& p : scratch_) p.weight = 1.0 / static_cast<double>(n);
  std::swap(particles_, scratch_);
  headings_valid_ = bins_valid_ = false;
  // nav2 resets w_slow = w_fast = 0 after injecting; the next update then restarts both at the
  // (low) likelihood of the lost belief and recovery stops after one small injection. Here the
  // averages run on as in Probabilistic Robotics' Augmented MCL (table 8.3), so injection
  // continues until the belief explains the scans as well as it used to.
}

const PoseHypothesis& ParticleFilter::computeEstimate() {
  const std::size_t m = particles_.size();
  hypotheses_.clear();
  if (m == 0) {
    hypotheses_.push_back(PoseHypothesis{});
    return hypotheses_.front();
  }
  // Bin every particle.
  bins_.clear();
  for (std::size_t i = 0; i < m; ++i)
    bin_of_[i] = bins_.insert(PoseBin::of(particles_[i].pose).key());
  const int nb = static_cast<int>(bins_.size());
  // Union the occupied bins with their occupied neighbours; visiting the 13 "forward"
  // neighbours of each bin covers every adjacent pair once.
  for (int b = 0; b < nb; ++b) parent_[b] = b;
  for (int b = 0; b < nb; ++b) {
    const PoseBin pb = PoseBin::fromKey(bins_.keyOf(b));
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dt = -1; dt <= 1; ++dt) {
          const int order = dx * 9 + dy * 3 + dt;
          if (order <= 0) continue;
          PoseBin q{pb.x + dx, pb.y + dy,
                    (pb.theta + dt + PoseBin::kThetaBins) % PoseBin::kThetaBins};
          const int nbr = bins_.find(q.key());
          if (nbr < 0) continue;
          unite(parent_, b, nbr);
        }
      }
    }
  }
  bins_valid_ = true;
  // Point every bin straight at its root: the per-particle loops below then read it.
  for (int b = 0; b < nb; ++b) parent_[b] = findRoot(parent_, b);
  // Per-cluster weight, mean position and mean heading vector.
  updateHeadings();
  acc_.clear();
  for (int b = 0; b < nb; ++b) cluster_of_root_[b] = -1;
  for (std::size_t i = 0; i < m; ++i) {
    const int r = parent_[bin_of_[i]];
    if (cluster_of_root_[r] < 0) {
      cluster_of_root_[r] = static_cast<int>(acc_.size());
      acc_.push_back({0, 0, 0, 0, 0});
    }
    Acc& a = acc_[static_cast<std::size_t>(cluster_of_root_[r])];
    const Particle& p = particles_[i];
    a.w += p.weight;
    a.x += p.weight * p.pose.x;
    a.y += p.weight * p.pose.y;
    a.c += p.weight * cos_[i];
    a.s += p.weight * sin_[i];
  }
  std::size_t best = 0;
  for (std::size_t c = 0; c < acc_.size(); ++c) {
    const Acc& a = acc_[c];
    PoseHypothesis h;
    h.weight = a.w;
    if (a.w > 0.0) h.mean = {a.x / a.w, a.y / a.w, std::atan2(a.s, a.c)};
    hypotheses_.push_back(h);
    if (a.w > acc_[best].w) best = c;
  }
  // Covariance of the heaviest cluster, heading deviations taken from the circular mean.
  PoseHypothesis& h = hypotheses_[best];
  // The sum of w d d^T, element (r, c) += (w d_r) d_c, in nine locals: an Eigen matrix on the
  // stack made every add wait for the store of the previous one.
  double sum[3][3] = {};
  for (std::size_t i = 0; i < m; ++i) {
    if (cluster_of_root_[parent_[bin_of_[i]]] != static_cast<int>(best)) continue;
    const Particle& p = particles_[i];
    const double d[3] = {p.pose.x - h.mean.x, p.pose.y - h.mean.y,
                         wrapAngle(p.pose.theta - h.mean.theta)};
    for (int r = 0; r < 3; ++r) {
      const double wd = p.weight * d[r];
      for (int c = 0; c < 3; ++c) sum[r][c] += wd * d[c];
    }
  }
  Eigen::Matrix3d cov;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) cov(r, c) = sum[r][c];
  }
  if (h.weight > 0.0) cov /= h.weight;
  h.covariance = cov;
  return h;
}

}  // namespace formsim
