#include "squirmers/resistance/batchelor_green.hpp"

#include "squirmers/core/errors.hpp"

namespace squirmers::resistance {

BatchelorGreen batchelor_green(double s, const Scalars& f) {
  core::require_greater("s (centre distance / radius)", s, 2.0);
  BatchelorGreen r;
  r.A = (4.0 / 3.0) * (f[XG11] - f[XG12]) / (s * (f[XA11] - f[XA12]));
  // 6(YA12 - YA11) w - 4(YB12 - YB11) omega = -8(YG11 - YG12)
  // 4(YB11 - YB12) w - 8(YC11 + YC12) omega = -16(YH11 + YH12)   (Cramer's rule)
  const double a11 = 6 * (f[YA12] - f[YA11]), a12 = -4 * (f[YB12] - f[YB11]);
  const double a21 = 4 * (f[YB11] - f[YB12]), a22 = -8 * (f[YC11] + f[YC12]);
  const double b1 = -8 * (f[YG11] - f[YG12]), b2 = -16 * (f[YH11] + f[YH12]);
  const double w = (b1 * a22 - a12 * b2) / (a11 * a22 - a12 * a21);
  r.B = 2 * w / s;
  return r;
}

}  // namespace squirmers::resistance
