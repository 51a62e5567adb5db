// The static reference of the run metrics (core/run/run_metrics.hpp) from the
// static-equilibrium solver: each wheel's share of the weight at rest and the
// rest position. It joins the two layers, above both: core/run does not know
// the analysis (which uses the run's total_weight), so the join lives with the
// commands (cli/) and the case (core/case).
#pragma once

#include "core/analysis/static_equilibrium.hpp"
#include "core/run/run_metrics.hpp"

namespace railcar {

/// From a solved rest: the wheel/rail contact forces of r.connectors (matched
/// by name to the wheel batch) and r.q; source "static equilibrium (<status>)".
/// If r was not found: empty loads and q (the metrics' fallback, total weight /
/// wheels and the initial state), `source` saying why ("the static-equilibrium
/// solver found no rest: <status>").
StaticReference static_reference(const Model& m, const EquilibriumResult& r);

/// Runs static_equilibrium(m, options) and returns the above.
StaticReference static_reference(const Model& m, const EquilibriumOptions& options = {});

}  // namespace railcar
