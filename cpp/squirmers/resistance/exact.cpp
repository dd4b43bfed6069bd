// The reference evaluator: near-contact form / all-s form / plain far-field series.
#include "squirmers/core/errors.hpp"
#include "squirmers/resistance/all_s_form.hpp"
#include "squirmers/resistance/lubrication.hpp"
#include "squirmers/resistance/scalars.hpp"

namespace squirmers::resistance {

const std::array<const char*, kNumScalars> kScalarNames = {
    "XA11", "XA12", "YA11", "YA12", "YB11", "YB12", "XC11", "XC12", "YC11", "YC12", "XG11",
    "XG12", "YG11", "YG12", "YH11", "YH12", "XM11", "XM12", "YM11", "YM12", "ZM11", "ZM12"};

Scalars exact(double s) {
  core::require_greater("s (centre distance / radius)", s, 2.0);
  const double xi = s - 2;
  if (xi < kHandOverXi) return near_contact(xi);
  if (s < kFarSeriesFrom) return default_series_forms().all_s(s);
  return default_series_forms().far_series(s);
}

}  // namespace squirmers::resistance
