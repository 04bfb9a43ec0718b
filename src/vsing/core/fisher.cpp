// Noise model and Fisher information.
#include "vsing/core/fisher.h"
#include "vsing/core/format_number.h"
#include "vsing/core/noise_range.h"

#include <cmath>

namespace vsing {

namespace {
void check_sigma(double s, const char* what) {
  if (!(std::isfinite(s) && s > 0)) throw Error(std::string(what) + " must be a positive finite number, got " + format_number(s));
}
void check_noise(double s, const char* what) {
  if (!noise_sigma_ok(s)) throw Error(std::string(what) + ": " + kNoiseSigmaExpected + ", got " + format_number(s));
}
}  // namespace

NoiseModel NoiseModel::uniform(int n, double sigma) {
  check_noise(sigma, "sigma");
  NoiseModel m;
  m.sigma_x = VecX::Constant(n, sigma);
  m.sigma_y = VecX::Constant(n, sigma);
  return m;
}

NoiseModel NoiseModel::from_pixels(int n, double sigma_px, double fx, double fy) {
  check_sigma(sigma_px, "sigma_px");
  check_sigma(fx, "fx");
  check_sigma(fy, "fy");
  check_noise(sigma_px / fx, "sigma_px / fx");
  check_noise(sigma_px / fy, "sigma_px / fy");
  NoiseModel m;
  m.sigma_x = VecX::Constant(n, sigma_px / fx);
  m.sigma_y = VecX::Constant(n, sigma_px / fy);
  return m;
}

VecX NoiseModel::information_diagonal() const {
  VecX s(2 * size());
  for (int i = 0; i < size(); ++i) {
    s[2 * i] = 1.0 / (sigma_x[i] * sigma_x[i]);
    s[2 * i + 1] = 1.0 / (sigma_y[i] * sigma_y[i]);
  }
  return s;
}

bool NoiseModel::is_isotropic() const {
  if (size() == 0) return true;
  const double s0 = sigma_x[0];
  return (sigma_x.array() == s0).all() && (sigma_y.array() == s0).all();
}

Mat6 fisher_information(const MatX6& L, const VecX& s) {
  return L.transpose() * s.asDiagonal() * L;
}

}  // namespace vsing
