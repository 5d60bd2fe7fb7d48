#pragma once
// Ranks played on one process for the reproducible sums (kernels/reproducible_sum.hpp): each
// "rank" runs its part of a sum through reproducible::SumRanks whose collectives are played in
// three rounds, every rank once a round. Round 0 gathers each rank's largest terms (max); round 1
// hands back the largest of all and gathers the ranks' integer parts on those grids (sum);
// round 2 hands back the largest and the parts' sums, so that each rank's result is the whole's.
#include "kernels/reproducible_sum.hpp"

#include <algorithm>
#include <vector>

namespace tensio::test {

class PlayedRanks {
public:
  // The collectives for one rank's call in the current round; Ranks derives from SumRanks.
  template <class Ranks = reproducible::SumRanks>
  Ranks collectives() {
    Ranks r;
    r.max = [this](std::vector<double>& values) {
      largest_.resize(std::max(largest_.size(), values.size()), 0.0);
      for (std::size_t k = 0; k < values.size(); ++k)
        if (round_ == 0)
          largest_[k] = std::max(largest_[k], values[k]);
        else
          values[k] = largest_[k];
    };
    r.sum = [this](std::vector<long>& values) {
      gathered_.resize(std::max(gathered_.size(), values.size()), 0);
      for (std::size_t k = 0; k < values.size(); ++k)
        if (round_ == 1)
          gathered_[k] += values[k];
        else if (round_ == 2)
          values[k] = parts_[k];
    };
    return r;
  }
  // After every rank's call of the round.
  void next_round() {
    if (round_ == 1)
      parts_ = gathered_;
    gathered_.clear();
    ++round_;
  }
  int round() const { return round_; }
  static constexpr int rounds = 3;

private:
  int round_ = 0;
  std::vector<double> largest_;
  std::vector<long> gathered_, parts_;
};

} // namespace tensio::test
