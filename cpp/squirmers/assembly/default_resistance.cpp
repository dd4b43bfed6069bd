#include "squirmers/assembly/default_resistance.hpp"

#include "squirmers/core/errors.hpp"

namespace squirmers::assembly {

// The resistance area has not landed on this branch yet: a scene whose spheres interact
// stops with this error; single-sphere scenes (no pairs) never call it.
ResistanceFunctions default_resistance() {
  return [](double) -> ResistanceScalars {
    throw core::SimulationError(
        "inert resistance functions (cpp/squirmers/resistance) are not built into this version");
  };
}

}  // namespace squirmers::assembly
