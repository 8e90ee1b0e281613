#include <chrono>
#include <cstdio>

#include "helmsman/planner/milp_planner.hpp"
#include "helmsman/planner/reference_problems.hpp"

using namespace helmsman::planner;
int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 60;
  auto clock = [] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  };
  const int only = argc > 2 ? std::atoi(argv[2]) : -1;
  for (int f = 0; f < 3; ++f) {
    if (only >= 0 && f != only) continue;
    PlannerParams params;
    params.formulation = f == 0 ? Formulation::paper : Formulation::ours;
    params.paper_semantics = f == 2;
    params.time_limit_s = 60;
    MilpPlanner planner(params, clock);
    Plan plan = planner.plan(paper_problem(steps));
    std::fflush(stdout);
    std::printf("%s%s: %s obj %.4f bound %.4f t %.3f s vars %d bins %d rows %d ws %d ver %d %s\n",
                to_string(params.formulation), f == 2 ? "(paper semantics)" : "",
                to_string(plan.status), plan.objective, plan.best_bound, plan.solve_time_s,
                plan.variables, plan.binaries, plan.constraints, plan.warm_start_used,
                plan.verified, plan.reason.c_str());
  }
}
