#include "trainer/report/ppo_diagnostics_plot.h"

#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "trainer/report/csv_plot.h"

namespace vpf::report {
namespace {

cv::Mat panel(const CsvColumns& csv, const std::string& file, const std::string& title, const std::string& y_label,
              const std::vector<std::pair<std::string, std::string>>& columns, bool log_y = false) {
  PlotOptions options;
  options.height_px = 330;
  options.log_y = log_y;
  Plot plot(title, "update", y_label, options);
  const std::vector<double>& x = csv.column("update", file);
  for (const auto& [column, label] : columns) plot.add_line(label, x, csv.column(column, file));
  return plot.render();
}

}  // namespace

void plot_ppo_diagnostics(const std::string& csv_file, const std::string& png_file) {
  const CsvColumns csv = read_csv_columns(csv_file);
  std::vector<cv::Mat> panels = {
      panel(csv, csv_file, "Critic: explained variance of the GAE returns", "explained variance",
            {{"explained_variance", "before the update"}, {"explained_variance_after", "after the update"}}),
      panel(csv, csv_file, "Critic: loss on the whole buffer", "0.5 E[(V - R)^2]",
            {{"critic_loss_before", "before"}, {"critic_loss_after", "after"}}, true),
      panel(csv, csv_file, "What the policy gradient sees", "share / correlation",
            {{"off_best_share", "steps off Eq. 9's best band"},
             {"adv_noise_corr_x", "corr(advantage, noise x)"},
             {"adv_noise_corr_y", "corr(advantage, noise y)"}}),
      panel(csv, csv_file, "Actor: weight change (L2)", "L2",
            {{"actor_step_l2", "this update"}, {"actor_moved_l2", "from the start"}}),
  };
  cv::Mat image;
  cv::vconcat(panels, image);
  if (!cv::imwrite(png_file, image)) throw std::runtime_error(png_file + ": cannot write the PNG");
}

}  // namespace vpf::report
