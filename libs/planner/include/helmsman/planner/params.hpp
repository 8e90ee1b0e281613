#pragma once
// Tuning of the MILP planner. Physical limits (speed, margins, horizon) belong to the
// PlanningProblem; these are the choices of model and solver.

#include <algorithm>
#include <string>

namespace helmsman::planner {

enum class Formulation {
  kPaper,       // Garofano et al. 2022: per-axis speed, axis-aligned boxes, sample instants, one M
  kContinuous,  // continuous-time safe, polygonal speed/accel, tight M, pruned binaries, seeded
};
const char* to_string(Formulation formulation);

struct PlannerParams {
  Formulation formulation = Formulation::kContinuous;
  double cost_x = 1.0;  // weight of |x - x_ref| per step [1/m]
  double cost_y = 1.0;  // weight of |y - y_ref| per step [1/m]
  // Sides of the polygon inscribed in the speed circle (continuous); >= 4.
  int speed_polygon_sides = 16;
  // Sides of the polygon inscribed in the acceleration circle (continuous); >= 4.
  int accel_polygon_sides = 8;
  double time_limit_s = 20.0;    // wall-clock limit of one plan (caller clock, else CBC) [s]
  int threads = 1;               // CBC threads (1 or 2 on the target machine)
  double relative_gap = 1e-6;    // stop when (objective - bound) / objective below this [-]
  double paper_big_m_m = 100.0;  // the paper's single big-M [m]
  // Extra clearance inside the MILP so solver round-off never fails the exact checker [m].
  double clearance_buffer_m = 1e-3;
  bool use_geometric_seed = true;
  // continuous: also seed from the visibility-graph path of every side assignment of the static
  // obstacles (up to 4 of them), descending the cheapest few (on `threads` threads). Off by
  // default: on the paper scenario no forced side beat the free seed's 117.5 after descent.
  bool homotopy_seeds = false;
  // continuous, every obstacle a static rectangle passed once (global plans): move the seed's
  // switch samples (where the path turns beside and behind each obstacle) and sides one
  // sample at a time while the exact LP of the move improves, before CBC. On the paper
  // scenario this reaches the proven optimum from the visibility-graph seed in ~50 LPs.
  bool switch_descent = true;
  // continuous, global plans: seeds of several homotopies (side assignments) descended,
  // the best kept for CBC. Off: the single visibility-graph seed (the layout benchmark's
  // baseline).
  bool multi_seed_descent = true;
  bool cut_generators = true;  // CBC's default cut generators
  // Do not start another lazy round with less than this share of the time limit left when
  // an incumbent exists: CBC's preprocessing and root overrun tiny limits.
  double min_round_share = 0.3;  // continuous: initial incumbent from a visibility-graph path
  // continuous, diagnostics: keep the paper's semantics (per-axis speed, boxes, samples only,
  // no acceleration) but use all the speed-ups, to show both reach the same optimum.
  bool paper_semantics = false;
  // continuous: per-step lower-bound rows cost_x*w_x(k) + cost_y*w_y(k) >= d_k, d_k the weighted
  // L1 distance from the reference at step k to the space outside the inflated obstacles
  // (valid for every safe plan); they lift the LP bound that fractional binaries ruin.
  // Off: the coupled row below gives a better bound alone, and the 60 extra rows made CBC
  // slower on the paper scenario (18.7 s with both vs 14.4 s coupled only, one run).
  bool step_bound_cuts = false;
  // With them, sloped rows (supporting lines of the cost's convex envelope over each
  // obstacle) that make the LP move the sample towards a face instead of paying d_k.
  // Off: on the paper scenario they lift the root bound only 23.4 -> 25.7 and CBC got slower.
  bool sloped_step_cuts = false;
  // continuous: one row sum_k cost_k >= the least cost of any face sequence the segment rows
  // allow (a DP that charges the corners a pass turns; <= 3 rectangles' worth of states).
  bool coupled_step_cut = true;
  // The last sample's deviation counts this many times: a tail cost standing for the
  // deviation that outlasts the horizon (receding mode; 1 = every sample alike) [-]. At
  // least 1: the model's cost bounds count every sample once.
  double terminal_weight = 1.0;
};

// Weight of sample k's deviation in a plan of `steps` steps (a terminal weight below 1 or
// NaN counts as 1).
inline double step_weight(const PlannerParams& params, int k, int steps) {
  return k == steps ? std::max(1.0, params.terminal_weight) : 1.0;
}

}  // namespace helmsman::planner
