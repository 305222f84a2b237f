// The linear model of a scenario's true plant ([simulation.plant]), for the
// loop analysis of a fixed controller on a perturbed plant (`adrc robust`,
// studies/robust.hpp). It is derived as [plant] derives the design model
// (docs/scenarios.md): the linearization of the truth's dynamics
// (sim/linearize_plant.hpp) at the design's operating point
// ([plant.operating_point]; 0 for an analytic or matrix design model), never
// a builtin's analytic design model, which holds nominal values (the case
// study's b0, not its b). B_f is the design model's (the channels the ESO's
// extended state stands for) when the truth has the design model's order n;
// a truth of another order (the IWP's, with its wheel-speed loop and motor)
// keeps its own disturbance inputs and gets the linearized map to its
// measured state (Cm), which a measured-state design (a G term) feeds back:
// a design of order n then needs the truth to measure n states.
// Without [simulation], the design model itself.
#pragma once

#include "adrc/design/augment.hpp"
#include "adrc/scenario/scenario.hpp"

namespace adrc::scenario {

// A ScenarioError, naming the source, for a truth whose m or r differ from
// the design model's, or whose linearization is unreliable there.
design::PlantModel true_model(const Scenario& s);

}  // namespace adrc::scenario
