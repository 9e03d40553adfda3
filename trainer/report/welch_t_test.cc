#include "trainer/report/welch_t_test.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "trainer/report/special_functions.h"
#include "trainer/report/summary_stats.h"

namespace vpf::report {

WelchResult welch_t_test(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() < 2 || b.size() < 2) throw std::invalid_argument("Welch t-test: each sample needs at least 2 values");
  const Summary sa = summarise(a), sb = summarise(b);           // throws on non-finite values
  const double va = sa.sd * sa.sd / static_cast<double>(sa.n);  // squared standard errors
  const double vb = sb.sd * sb.sd / static_cast<double>(sb.n);
  WelchResult r;
  r.mean_difference = sa.mean - sb.mean;
  const double se2 = va + vb;
  if (!(se2 > 0)) {
    r.df = std::numeric_limits<double>::quiet_NaN();
    r.t = r.mean_difference == 0 ? 0.0 : std::copysign(INFINITY, r.mean_difference);
    r.p_value = r.mean_difference == 0 ? 1.0 : 0.0;
    return r;
  }
  r.t = r.mean_difference / std::sqrt(se2);
  r.df = se2 * se2 / (va * va / static_cast<double>(sa.n - 1) + vb * vb / static_cast<double>(sb.n - 1));
  r.p_value = student_t_two_sided_p(r.t, r.df);
  return r;
}

}  // namespace vpf::report
