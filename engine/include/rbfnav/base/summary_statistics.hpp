// Mean, standard deviation and 95% confidence interval of a sample, as the
// sweeps report them across seeds.
//
// Thread safety: pure functions.
#pragma once

#include <cstddef>
#include <vector>

namespace rbfnav {

struct SampleSummary {
  std::size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;    ///< sample standard deviation (n - 1); 0 for n < 2
  double ci95 = 0.0;  ///< half-width: t(0.975, n - 1) sd / sqrt(n); 0 for n < 2
};

/// Student's t quantile t(0.975, dof) for dof >= 1 (exact table to 30,
/// then the large-sample expansion; within 1e-3 of the exact value). 0 for dof 0.
double student_t_975(std::size_t dof);

/// Summary of the sample xs (n = xs.size(); all zeros for an empty one).
SampleSummary summarize(const std::vector<double>& xs);

}  // namespace rbfnav
