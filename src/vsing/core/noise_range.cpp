// The range of image noise σ with which F can be formed.
#include "vsing/core/noise_range.h"

namespace vsing {

bool noise_sigma_ok(double sigma) { return sigma >= kMinNoiseSigma && sigma <= kMaxNoiseSigma; }

}  // namespace vsing
