// The particle filter the paper uses for every search over a few continuous parameters (vehicle
// rectangle III-A, floor IV-A, steering wheel IV-B): hypotheses drawn from a uniform prior,
// weighted by their score, resampled, perturbed by a diffusion that shrinks over the iterations,
// and redrawn from the prior when they leave it. The best hypothesis seen is kept and survives
// each resampling unperturbed.
//
// The weights are exp((P - P_best) / sigma(P)): the spread of the scores sets the temperature, so
// the filter behaves the same whatever the score's unit. Resampling is systematic. Deterministic
// for a given generator state.
#ifndef INGRESS_PERCEPTION_INTERNAL_PARTICLE_FILTER_H_
#define INGRESS_PERCEPTION_INTERNAL_PARTICLE_FILTER_H_

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/check.h"

namespace ingress::perception {

template <typename State>
struct ParticleFilterResult {
  State best{};
  double score = -std::numeric_limits<double>::infinity();
  int scores_evaluated = 0;
};

// `prior(rng)` draws a state; `allows(state)` says whether it is inside the prior's support;
// `score(state)` rates it (higher is better); `perturb(state, diffusion, rng)` moves it by noise
// scaled by `diffusion`, which falls linearly from 1 to `final_diffusion` over the iterations.
template <typename State, typename Prior, typename Allows, typename Score, typename Perturb>
ParticleFilterResult<State> RunParticleFilter(int particles, int iterations, double final_diffusion,
                                              std::mt19937_64& rng, Prior prior, Allows allows,
                                              Score score, Perturb perturb) {
  INGRESS_CHECK(particles > 0 && iterations > 0, "at least one particle and one iteration");
  ParticleFilterResult<State> result;
  const int n = particles;
  std::vector<State> current(n), next(n);
  std::vector<double> scores(n), weights(n);
  for (State& p : current) p = prior(rng);
  for (int iteration = 0; iteration < iterations; ++iteration) {
    double best = -std::numeric_limits<double>::infinity(), sum = 0, sum_sq = 0;
    int best_index = 0;
    for (int i = 0; i < n; ++i) {
      scores[i] = score(current[i]);
      sum += scores[i], sum_sq += scores[i] * scores[i];
      if (scores[i] > best) best = scores[i], best_index = i;
    }
    result.scores_evaluated += n;
    if (best > result.score) result.score = best, result.best = current[best_index];
    const double mean = sum / n;
    const double temperature = std::max(std::sqrt(std::max(sum_sq / n - mean * mean, 0.0)), 1e-9);
    double total = 0;
    for (int i = 0; i < n; ++i) total += weights[i] = std::exp((scores[i] - best) / temperature);
    std::uniform_real_distribution<double> start(0.0, total / n);
    double target = start(rng), cumulative = weights[0];
    int source = 0;
    for (int i = 0; i < n; ++i) {
      while (cumulative < target && source + 1 < n) cumulative += weights[++source];
      next[i] = current[source];
      target += total / n;
    }
    const double diffusion =
        1.0 - (1.0 - final_diffusion) * iteration / std::max(1, iterations - 1);
    next[0] = result.best;
    for (int i = 1; i < n; ++i) {
      perturb(next[i], diffusion, rng);
      if (!allows(next[i])) next[i] = prior(rng);
    }
    current.swap(next);
  }
  return result;
}

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_INTERNAL_PARTICLE_FILTER_H_
