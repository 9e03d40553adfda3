#pragma once
// Plots chosen columns of a CSV file (a metrics log: "epoch,train_loss,test_loss"):
// one x column against one or more y columns. The first non-comment line is the header;
// lines starting with '#' and blank lines are skipped; empty cells or "nan" are gaps.

#include <string>
#include <vector>

#include "trainer/report/plot.h"

namespace vpf::report {

struct CsvColumns {
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;  // values[c][row]
  const std::vector<double>& column(const std::string& name, const std::string& file) const;
};

// Throws std::runtime_error "FILE:LINE: ..." for a missing file, a row with the wrong
// number of cells or a cell that is not a number; "FILE: no column 'x'" for a bad name.
CsvColumns read_csv_columns(const std::string& file);

void plot_csv_columns(const std::string& csv_file, const std::string& x_column,
                      const std::vector<std::string>& y_columns, const std::string& png_file, const std::string& title,
                      const std::string& y_label, PlotOptions options = {});

}  // namespace vpf::report
