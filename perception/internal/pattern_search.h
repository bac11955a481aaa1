// Compass search (Kolda, Lewis and Torczon, "Optimization by direct search", SIAM Review 2003):
// the local refinement after a particle filter, on a score with no gradient.
//
// From `best`, each parameter in turn is moved one step down and one step up; every move that
// stays allowed and raises the score is kept at once. Passes repeat until one improves nothing
// (at most `max_passes`); then every step is halved, `rounds` times in all.
#ifndef INGRESS_PERCEPTION_INTERNAL_PATTERN_SEARCH_H_
#define INGRESS_PERCEPTION_INTERNAL_PATTERN_SEARCH_H_

#include <array>
#include <cstddef>

namespace ingress::perception {

// `move(state, parameter, delta)` changes one parameter of a copy; `allows(state)` says whether a
// state is inside the search box; `score(state)` is maximized. `best_score` is the score of
// `best` on entry and of the result on return; `evaluated` counts the scores computed.
template <typename State, std::size_t N, typename Move, typename Allows, typename Score>
State PatternSearch(State best, double& best_score, std::array<double, N> steps, int rounds,
                    int max_passes, Move move, Allows allows, Score score, int& evaluated) {
  for (int round = 0; round < rounds; ++round) {
    for (int pass = 0; pass < max_passes; ++pass) {
      bool improved = false;
      for (std::size_t parameter = 0; parameter < N; ++parameter) {
        for (const double sign : {-1.0, 1.0}) {
          State candidate = best;
          move(candidate, parameter, sign * steps[parameter]);
          if (!allows(candidate)) continue;
          const double s = score(candidate);
          ++evaluated;
          if (s > best_score) best = candidate, best_score = s, improved = true;
        }
      }
      if (!improved) break;
    }
    for (double& step : steps) step /= 2;
  }
  return best;
}

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_INTERNAL_PATTERN_SEARCH_H_
