#pragma once
// The paper's step reward (paper §5, Eq. 9): a function of the TCP's distance to the path
// alone (Eq. 10; see path_geometry.h for the distance).

namespace vpf::task {

// The paper's acceptable following distance (paper §5): within it the TCP "follows" the path.
inline constexpr double kAcceptableFollowingDistance_m = 0.02;

// Eq. 9 as a table of bands: the reward for the first band whose upper bound the distance
// is strictly below ("Δ < 0.01 → +10"). Defaults are the paper's; change them to explore
// other shapings without touching the code.
struct RewardTable {
  double on_path_below_m = 0.01;  // Δ < 0.01 m
  double on_path_reward = 10.0;
  double close_below_m = 0.02;  // Δ < 0.02 m (the acceptable following distance)
  double close_reward = 5.0;
  double near_below_m = 0.05;  // Δ < 0.05 m
  double near_reward = -1.0;
  double off_below_m = 0.1;  // Δ < 0.1 m
  double off_reward = -2.0;
  double lost_reward = -5.0;  // otherwise
};

// Reward for one step at the given distance to the path. Throws std::invalid_argument for
// a negative or NaN distance (a bug upstream, not a far-away TCP); +inf is "lost".
double step_reward(double distance_m, const RewardTable& table = RewardTable{});

}  // namespace vpf::task
