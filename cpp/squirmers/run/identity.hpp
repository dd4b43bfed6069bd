// The database identity a run file records (/parameters/database): which inert resistance
// evaluator and which squirming model the engine used. The squirmer pair database is a later
// issue; until then the squirming model is the solitary one (assembly::SolitarySquirming).
#pragma once

#include <string>

namespace squirmers::run {

// "table near_pieces=8 far_pieces=16 degree=10" (resistance::default_table()'s resolution).
std::string resistance_identity();
// "solitary" (dynamics::Simulation's default squirming model).
std::string squirming_identity();

}  // namespace squirmers::run
