// Special functions, Mann-Whitney U and Welch's t against closed forms, hand-worked
// examples and independent computations (enumeration, numerical integration).
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "trainer/report/mann_whitney.h"
#include "trainer/report/special_functions.h"
#include "trainer/report/welch_t_test.h"

namespace vpf::report {
namespace {

TEST(IncompleteBeta, ClosedForms) {
  for (double x : {0.0, 1e-6, 0.1, 0.37, 0.5, 0.8, 0.999, 1.0}) {
    EXPECT_NEAR(regularised_incomplete_beta(1, 1, x), x, 1e-14);                          // uniform
    EXPECT_NEAR(regularised_incomplete_beta(3.5, 1, x), std::pow(x, 3.5), 1e-13);         // I_x(a,1) = x^a
    EXPECT_NEAR(regularised_incomplete_beta(1, 4, x), 1 - std::pow(1 - x, 4), 1e-13);     // 1-(1-x)^b
    EXPECT_NEAR(regularised_incomplete_beta(2, 2, x), 3 * x * x - 2 * x * x * x, 1e-13);  // 3x²-2x³
  }
  EXPECT_NEAR(regularised_incomplete_beta(50, 50, 0.5), 0.5, 1e-12);  // symmetry
  // Symmetry relation on both sides of the continued fraction's switch point.
  for (double x : {0.2, 0.45, 0.55, 0.9})
    EXPECT_NEAR(regularised_incomplete_beta(7.3, 2.1, x), 1 - regularised_incomplete_beta(2.1, 7.3, 1 - x), 1e-13);
  EXPECT_THROW(regularised_incomplete_beta(0, 1, 0.5), std::invalid_argument);
  EXPECT_THROW(regularised_incomplete_beta(1, 1, 1.5), std::invalid_argument);
}

TEST(StudentT, ClosedFormsForOneAndTwoDegreesOfFreedom) {
  for (double t : {-30.0, -2.0, -0.3, 0.0, 0.7, 1.5, 12.0}) {
    EXPECT_NEAR(student_t_cdf(t, 1), 0.5 + std::atan(t) / M_PI, 1e-13) << t;  // Cauchy
    EXPECT_NEAR(student_t_cdf(t, 2), 0.5 + t / (2 * std::sqrt(2 + t * t)), 1e-13) << t;
  }
}

TEST(StudentT, TableCriticalValues) {
  // Two-sided 5 % critical values from any t table: df 10 -> 2.228138852,
  // df 4 -> 2.776445105; df -> infinity: the normal's 1.959963985.
  EXPECT_NEAR(student_t_two_sided_p(2.228138852, 10), 0.05, 1e-9);
  EXPECT_NEAR(student_t_two_sided_p(-2.776445105, 4), 0.05, 1e-9);
  EXPECT_NEAR(student_t_two_sided_p(1.959963985, 1e7), 0.05, 1e-6);
  EXPECT_NEAR(normal_cdf(1.959963985), 0.975, 1e-9);
  EXPECT_NEAR(normal_cdf(-1.0), 0.158655254, 1e-9);
}

// Two-sided p by Simpson's rule on the t density: independent of the incomplete beta.
double integrated_two_sided_p(double t, double df) {
  const double c = std::exp(std::lgamma((df + 1) / 2) - std::lgamma(df / 2)) / std::sqrt(df * M_PI);
  auto density = [&](double x) { return c * std::pow(1 + x * x / df, -(df + 1) / 2); };
  const int n = 20000;
  const double h = std::fabs(t) / n;
  double sum = density(0) + density(std::fabs(t));
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * density(i * h);
  return 1 - 2 * sum * h / 3;
}

TEST(WelchTTest, HandWorkedExample) {
  // a = 1..5: mean 3, s² = 2.5; b = 2, 4, ..., 10: mean 6, s² = 10.
  // se² = 2.5/5 + 10/5 = 2.5, t = -3 / sqrt(2.5) = -1.8973666;
  // df = 2.5² / (0.5²/4 + 2²/4) = 6.25 / 1.0625 = 5.8823529.
  const WelchResult r = welch_t_test({1, 2, 3, 4, 5}, {2, 4, 6, 8, 10});
  EXPECT_NEAR(r.t, -1.8973666, 1e-7);
  EXPECT_NEAR(r.df, 5.8823529, 1e-7);
  EXPECT_DOUBLE_EQ(r.mean_difference, -3);
  EXPECT_NEAR(r.p_value, integrated_two_sided_p(r.t, r.df), 1e-9);
  EXPECT_GT(r.p_value, 0.05);  // not significant: large spread for the difference
  EXPECT_LT(r.p_value, 0.2);
}

TEST(WelchTTest, SeparatedSamplesAreSignificantAndSymmetric) {
  const std::vector<double> sl = {39.1, 37.0, 41.5, 39.0, 40.2, 38.4, 39.9, 40.8, 37.9, 39.2};
  const std::vector<double> hybrid = {30.9, 29.0, 32.5, 30.5, 31.2, 30.1, 31.8, 29.7, 30.4, 32.0};
  const WelchResult ab = welch_t_test(sl, hybrid), ba = welch_t_test(hybrid, sl);
  EXPECT_LT(ab.p_value, 1e-6);
  EXPECT_NEAR(ab.t, -ba.t, 1e-12);
  EXPECT_NEAR(ab.p_value, ba.p_value, 1e-15);
  EXPECT_NEAR(ab.p_value, integrated_two_sided_p(ab.t, ab.df), 1e-9);
}

TEST(WelchTTest, DegenerateAndBadInput) {
  EXPECT_DOUBLE_EQ(welch_t_test({2, 2}, {2, 2}).p_value, 1.0);
  EXPECT_DOUBLE_EQ(welch_t_test({2, 2}, {3, 3}).p_value, 0.0);
  EXPECT_THROW(welch_t_test({1}, {2, 3}), std::invalid_argument);
}

TEST(MannWhitney, ExactDistributionOfTwoAgainstTwo) {
  // The 6 orderings of aabb give U = 0, 1, 2, 2, 3, 4.
  EXPECT_NEAR(mann_whitney_exact_cdf(2, 2, 0), 1.0 / 6, 1e-15);
  EXPECT_NEAR(mann_whitney_exact_cdf(2, 2, 1), 2.0 / 6, 1e-15);
  EXPECT_NEAR(mann_whitney_exact_cdf(2, 2, 2), 4.0 / 6, 1e-15);
  EXPECT_NEAR(mann_whitney_exact_cdf(2, 2, 3), 5.0 / 6, 1e-15);
  EXPECT_DOUBLE_EQ(mann_whitney_exact_cdf(2, 2, 4), 1.0);
}

TEST(MannWhitney, FullySeparatedSamples) {
  // 3 vs 3, a all below b: U_a = 0, P(U <= 0) = 1 / C(6, 3) = 1/20, p = 0.1.
  const MannWhitneyResult small = mann_whitney_u({1, 2, 3}, {4, 5, 6});
  EXPECT_TRUE(small.exact);
  EXPECT_DOUBLE_EQ(small.u_a, 0);
  EXPECT_DOUBLE_EQ(small.u_b, 9);
  EXPECT_NEAR(small.p_value, 0.1, 1e-15);
  // 10 vs 10 (Table IV's design), separated: p = 2 / C(20, 10) = 2 / 184756.
  std::vector<double> a, b;
  for (int i = 0; i < 10; ++i) a.push_back(30 + i * 0.3), b.push_back(38 + i * 0.4);
  EXPECT_NEAR(mann_whitney_u(a, b).p_value, 2.0 / 184756, 1e-18);
  EXPECT_NEAR(mann_whitney_u(b, a).p_value, 2.0 / 184756, 1e-18);
  EXPECT_DOUBLE_EQ(mann_whitney_u(b, a).u_a, 100);
}

TEST(MannWhitney, HollanderWolfeExampleMatchesEnumeration) {
  // R's ?wilcox.test example (Hollander & Wolfe 1973, p. 69): W = U_x = 35 (counted by
  // hand: 1+1+5+3+5+5+5+5+0+5 pairs x > y), one-sided p 0.1272, two-sided 0.2544.
  const std::vector<double> x = {0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46};
  const std::vector<double> y = {1.15, 0.88, 0.90, 0.74, 1.21};
  const MannWhitneyResult r = mann_whitney_u(x, y);
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.u_a, 35);
  EXPECT_NEAR(r.p_value, 0.2544, 1e-4);
  // Independent check: enumerate all C(15, 5) = 3003 ways to pick y's ranks.
  int as_extreme = 0, total = 0;
  for (int mask = 0; mask < (1 << 15); ++mask) {
    if (__builtin_popcount(mask) != 5) continue;
    ++total;
    int u_y = 0;  // pairs (y > x): each y rank r beats (r - 1 - y's below it) x's
    int ys_below = 0;
    for (int rank = 0; rank < 15; ++rank)
      if (mask & (1 << rank)) u_y += rank - ys_below++;
    if (std::min(u_y, 50 - u_y) <= 15) ++as_extreme;  // min(U) observed: min(35, 15) = 15
  }
  EXPECT_EQ(total, 3003);
  EXPECT_NEAR(r.p_value, static_cast<double>(as_extreme) / total, 1e-12);
}

TEST(MannWhitney, TiesUseTheCorrectedNormalApproximation) {
  // Pooled 1 2 2 2 3 3 4 5; mid-ranks 1, 3, 3, 3, 5.5, 5.5, 7, 8. R_a = 1+3+3+5.5 = 12.5,
  // U_a = 12.5 - 10 = 2.5. Ties: 3³-3 + 2³-2 = 30; var = 16/12 (9 - 30/56) = 11.285714;
  // z = (2.5 - 8 + 0.5) / sqrt(11.285714) = -1.4883507; p = 2 Phi(-1.48835) = 0.13666
  // (R: wilcox.test(c(1,2,2,3), c(2,3,4,5)) gives W = 2.5, p-value = 0.1367).
  const MannWhitneyResult r = mann_whitney_u({1, 2, 2, 3}, {2, 3, 4, 5});
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.u_a, 2.5);
  EXPECT_NEAR(r.z, -1.4883507, 1e-6);
  EXPECT_NEAR(r.p_value, 2 * normal_cdf(-1.4883507), 1e-6);
  EXPECT_NEAR(r.p_value, 0.1367, 1e-4);
}

TEST(MannWhitney, LargeSamplesUseTheApproximationAndAgreeWithExact) {
  // 60 vs 60 without ties: past the exact limit, so the normal approximation is used.
  std::vector<double> a, b;
  for (int i = 0; i < 60; ++i) a.push_back(i * 2.0), b.push_back(i * 2.0 + 13.0);
  // By hand: b_j = 13 + 2j is above a_i = 2i for i <= 6 + j, so U_b = sum_j min(7 + j, 60)
  // = (54 * 7 + 53 * 54 / 2) + 6 * 60 = 2169 and U_a = 3600 - 2169 = 1431. No ties:
  // var = 3600 * 121 / 12 = 36300; z = (1431 - 1800 + 0.5) / sqrt(36300) = -1.9341234.
  const MannWhitneyResult r = mann_whitney_u(a, b);
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.u_a, 1431);
  EXPECT_NEAR(r.z, -1.9341234, 1e-6);
  EXPECT_NEAR(r.p_value, 2 * normal_cdf(-1.9341234), 1e-6);  // 0.0531
  // At 30 vs 30 both methods are available: exact and approximate p agree closely.
  std::vector<double> a30(a.begin(), a.begin() + 30), b30(b.begin(), b.begin() + 30);
  const MannWhitneyResult exact = mann_whitney_u(a30, b30);
  ASSERT_TRUE(exact.exact);
  const double n = 60, var = 30.0 * 30 / 12 * (n + 1);
  const double z = (std::min(exact.u_a, exact.u_b) - 450 + 0.5) / std::sqrt(var);
  EXPECT_NEAR(exact.p_value, 2 * normal_cdf(z), 0.01);
}

TEST(MannWhitney, DegenerateAndBadInput) {
  EXPECT_DOUBLE_EQ(mann_whitney_u({1, 1, 1}, {1, 1}).p_value, 1.0);
  EXPECT_THROW(mann_whitney_u({}, {1}), std::invalid_argument);
  EXPECT_THROW(mann_whitney_u({1, NAN}, {1}), std::invalid_argument);
}

}  // namespace
}  // namespace vpf::report
