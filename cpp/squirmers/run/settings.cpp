#include "squirmers/run/settings.hpp"

#include <cmath>

#include "squirmers/core/errors.hpp"

namespace squirmers::run {

namespace {
// |x − round(x)| within 1e-9·max(1, |x|): a whole number up to round-off in the division.
bool whole(double x) { return std::abs(x - std::nearbyint(x)) <= 1e-9 * std::max(1.0, std::abs(x)); }
}  // namespace

void Settings::validate(const dynamics::Scene& scene) const {
  core::require_greater("t_end", t_end, 0.0);
  core::require_greater("frame_interval", frame_interval, 0.0);
  if (frame_interval > t_end)
    throw std::invalid_argument(core::concat("frame_interval must lie in (0, t_end = ", t_end,
                                             "], got ", frame_interval));
  if (!whole(t_end / frame_interval))
    throw std::invalid_argument(core::concat("t_end / frame_interval must be a whole number, got ",
                                             t_end, " / ", frame_interval));
  core::require_in("average_from", average_from, 0.0, t_end);
  if (restart_every < 1)
    throw std::invalid_argument(core::concat("restart_every must be >= 1, got ", restart_every));
  if (scene.integrator == dynamics::IntegratorKind::AB4 && !whole(frame_interval / scene.dt))
    throw std::invalid_argument(core::concat("frame_interval must be a whole number of steps dt = ",
                                             scene.dt, " (fixed-step ab4), got ", frame_interval));
}

long Settings::frames() const { return std::lround(t_end / frame_interval); }

}  // namespace squirmers::run
