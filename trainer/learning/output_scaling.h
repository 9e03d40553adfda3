#pragma once
// Eq. 1-2 of the paper (paper §4): actor outputs are standardised (Eq. 1) and then
// min-max normalised to [-1, 1] (Eq. 2) so that the tanh output can reach every label.
// Per action component d (dx, dy):
//   s = (y - mean_d) / sd_d                                  (Eq. 1)
//   n = 2 (s - s_min_d) / (s_max_d - s_min_d) - 1            (Eq. 2)
// and the inverse maps an actor output n back to metres. Fitted on the training labels
// and stored in every checkpoint. Pure: no torch, no DDS.
// sd is the population standard deviation (divide by N) [ours: the paper does not say].

#include <array>
#include <string>
#include <vector>

namespace vpf::trainer {

class OutputScaling {
 public:
  static constexpr int kDims = 2;  // (dx_m, dy_m)
  using Vec = std::array<double, kDims>;

  OutputScaling() = default;  // identity-free: unusable until fitted or loaded
  // Throws InputError for no labels, non-finite labels, or a component that never varies.
  static OutputScaling fit(const std::vector<Vec>& labels_m);
  // From the 8 numbers of to_values(); throws InputError when they are not a valid scaling.
  static OutputScaling from_values(const std::vector<double>& values);

  Vec forward(const Vec& label_m) const;     // metres -> [-1, 1]
  Vec inverse(const Vec& normalised) const;  // [-1, 1] -> metres
  // d(metres)/d(normalised) of component d: turns a normalised error into metres.
  double metres_per_unit(int d) const;

  std::vector<double> to_values() const;  // mean, sd, s_min, s_max per component
  std::string describe() const;
  bool fitted() const { return fitted_; }

 private:
  Vec mean_m_{}, sd_m_{}, s_min_{}, s_max_{};
  bool fitted_ = false;
};

}  // namespace vpf::trainer
