#pragma once
// The paper's figures (paper §7) as PNG files, from plain vectors: thin wrappers around
// Plot that fix titles, axis labels and units. Each throws std::invalid_argument for
// inconsistent lengths and std::runtime_error when the file cannot be written.

#include <string>
#include <vector>

#include "trainer/report/plot.h"

namespace vpf::report {

struct Curve {  // one polyline in the workbench plane, or one quantity along a path
  std::vector<double> x, y;
};

// Fig. 6a: train and test loss (MAE, normalised units) per epoch; epoch i = index i.
void plot_loss_curves(const std::vector<double>& train_loss, const std::vector<double>& test_loss,
                      const std::string& png_file, bool log_y = true);

// Fig. 6b: return per episode and its trailing mean over the last `window` episodes
// (paper §5: 100; fewer at the start, where fewer exist).
void plot_rewards(const std::vector<double>& episode_reward, const std::string& png_file, std::size_t window = 100);
std::vector<double> trailing_mean(const std::vector<double>& values, std::size_t window);

// Fig. 8a: the path and the TCP's trajectory in +x and -x, workbench metres, equal aspect.
void plot_trajectories(const Curve& path_m, const Curve& plus_x_m, const Curve& minus_x_m, const std::string& png_file);

// Fig. 8b: error (mm) along the path for both directions; x is whatever the caller
// chose to measure along (name it in x_label, e.g. "distance along the path (m)").
void plot_error_along_path(const Curve& plus_x_mm, const Curve& minus_x_mm, const std::string& x_label,
                           const std::string& png_file);

// Fig. 9: mechanical power of each axis (A1..An, W) over time (s); power_w[k][i] is axis
// k at time_s[i]. `title` names the run, e.g. "hybrid, +x".
void plot_axis_power(const std::vector<double>& time_s, const std::vector<std::vector<double>>& power_w,
                     const std::string& title, const std::string& png_file);

}  // namespace vpf::report
