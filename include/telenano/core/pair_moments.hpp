// Running sums of two variables, their squares and their product: the
// means, (population) variances and covariance of paired samples in one
// pass. Real-time safe: no allocation.
#pragma once

namespace telenano {

struct PairMoments {
  double n = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;

  void add(double x, double y) noexcept {
    n += 1.0;
    sx += x;
    sy += y;
    sxx += x * x;
    syy += y * y;
    sxy += x * y;
  }
  double mean_x() const noexcept { return sx / n; }
  double mean_y() const noexcept { return sy / n; }
  double var_x() const noexcept { return sxx / n - mean_x() * mean_x(); }
  double var_y() const noexcept { return syy / n - mean_y() * mean_y(); }
  double cov() const noexcept { return sxy / n - mean_x() * mean_y(); }
};

}  // namespace telenano
