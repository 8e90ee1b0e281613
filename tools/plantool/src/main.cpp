// helmsman-plantool: offline MILP planning and the planner benchmark.

#include "commands.hpp"
#include "helmsman/cli/cli.hpp"

namespace helmsman::plantool {
namespace {

constexpr const char* kNotes =
    R"(Human-readable text goes to stderr; --json prints exactly one JSON object on stdout.)";

int dispatch(int argc, char** argv) {
  cli::App app("helmsman-plantool", "Offline MILP planning and the planner benchmark.",
               "0 ok, 1 planning failed, 2 bad usage or bad input");
  app.notes(kNotes);
  BenchArgs bench;
  auto* b = app.add_subcommand(
      "bench",
      "Paper scenario global plan (ours vs the paper's formulation, same run), receding horizon "
      "through the three-target Imazu encounters with 3 and with 5 targets (config/planner.yaml; "
      "--colregs: with the COLREGs mode), optional scaling table (steps x obstacles).");
  b->add_option("--runs", bench.runs, "runs per figure (default 5)")->check(cli::integer(1, 1000));
  b->add_option("--threads", bench.threads, "solver threads (default 1)")
      ->check(cli::integer(1, 256));
  b->add_option("--replans", bench.replans, "receding replans per target count (default 1000)")
      ->check(cli::integer(1, 100'000));
  b->add_option("--seed", bench.seed, "receding: seed of the encounters' variation (default 1)")
      ->check(cli::integer(0, 1'000'000'000));
  b->add_option("--config", bench.config,
                "receding: planner config (default as for plan: config/planner.yaml)")
      ->type_name("FILE");
  b->add_flag("--receding-only", bench.receding_only, "only the receding-horizon figures");
  b->add_flag("--scaling", bench.scaling, "also the scaling table (steps x obstacles)");
  b->add_flag("--colregs", bench.colregs, "receding horizon with the COLREGs mode");
  b->add_option("--layouts", bench.layouts,
                "only the layout benchmark: the 0.25 s global plan on seeded random layouts 1..N "
                "against their proven optima (the optima of 1..20 are cached)")
      ->check(cli::integer(1, 10'000));
  b->add_flag("--recompute", bench.recompute,
              "layouts: prove every optimum again and rewrite the cache (minutes)");
  b->add_option("--proof-limit", bench.proof_limit_s,
                "layouts: time limit of a proof, with --recompute or a layout not cached "
                "(default 120 s)")
      ->check(cli::number(1.0, 86'400.0));
  b->add_option("--proof-jobs", bench.proof_jobs, "layouts: proofs side by side (default 2)")
      ->check(cli::integer(1, 64));
  b->add_option("--layout-limit", bench.layout_limit_s,
                "layouts: time limit of the plan judged against the optimum (default 0.25 s)")
      ->check(cli::number(0.01, 3600.0));
  b->add_flag("--cpu-clock", bench.cpu_clock,
              "layouts: the 0.25 s limit on the planning thread's CPU time (what other load on "
              "a shared machine does not take away); default wall time");
  b->add_option("--layouts-cache", bench.layouts_cache,
                "layouts: the optima's file (default config/bench/planner_layouts.json)")
      ->type_name("FILE");
  cli::add_json(*b, bench.json);
  PlanArgs plan;
  auto* p = app.add_subcommand("plan",
                               "Plan a scenario; prints status, timing and the plan; --csv "
                               "writes it.");
  p->add_option("--scenario", plan.scenario, "scenario file")->type_name("FILE")->required();
  p->add_option("--mode", plan.mode, "global (default) or receding")
      ->check(cli::one_of({"global", "receding"}));
  p->add_option("--formulation", plan.formulation, "continuous or paper (default: the config's)")
      ->check(cli::one_of({"continuous", "paper"}));
  p->add_option("--steps", plan.steps, "global: time steps N (default 60)")
      ->check(cli::integer(1, 1000));
  p->add_option("--config", plan.config,
                "planner config (default config/planner.yaml from the working directory or a "
                "parent, else the built-in defaults)")
      ->type_name("FILE");
  p->add_option("--csv", plan.csv, "write the plan (t, x, y, vx, vy)")->type_name("OUT");
  cli::add_json(*p, plan.json);
  app.require_subcommand(1);
  if (const auto code = app.parse_args(argc, argv)) return *code;
  return cli::run(app, [&] { return b->parsed() ? run_bench(bench) : run_plan(plan); });
}

}  // namespace
}  // namespace helmsman::plantool

int main(int argc, char** argv) { return helmsman::plantool::dispatch(argc, argv); }
