// FE elasto-plastic throughput: Griffiths & Lane (1999) example 1
// by FE strength reduction (benchmarks/verification/griffiths-lane-1, target
// ≤ 20 s serial) and the CI strip footing (undrained, B-bar), reported as
// DOFs × Newton iterations per second — the rate that sets the cost of a
// trial, whatever the number of trials; and the two-layer cut of
// benchmarks/perf/two-layer-cut.toml.
//
//   OMP_NUM_THREADS=1 build/benchmarks/perf/bench_fem_srm --benchmark_counters_tabular=true
//   (--benchmark_filter=GriffithsLane/2000 for one mesh, TwoLayerCut for the cut)
#include <benchmark/benchmark.h>

#include <string>

#include "core/case.h"
#include "core/dry.h"
#include "coupling/srm_run.h"
#include "fem/mpi_session.h"
#include "fem/mechanics/strength_reduction.h"
#include "fem/mechanics/strip_footing.h"

using namespace slopelab;

namespace {

core::Case verification_case(const std::string& name) {
  return core::read_case(std::string(SLOPELAB_SOURCE_DIR) + "/benchmarks/verification/" + name + "/case.toml");
}

void report(benchmark::State& state, std::size_t dofs, int iterations, double seconds) {
  state.counters["dofs"] = static_cast<double>(dofs);
  state.counters["newton_its"] = iterations;
  state.counters["dof_its_per_s"] = static_cast<double>(dofs) * iterations / seconds;
}

// The whole strength reduction as `slopelab srm --solver fem` runs it
// (meshing included, no files); range(0): mesh size in mm (0: the case's).
void GriffithsLane(benchmark::State& state) {
  core::Case study_case = verification_case("griffiths-lane-1");
  if (state.range(0) > 0) study_case.srm->fem.mesh_size = 1e-3 * static_cast<double>(state.range(0));
  const core::Dry dry;
  fem::SrmResult result;
  for (auto _ : state) result = fem::run_strength_reduction(study_case, dry, {});
  int iterations = 0;
  for (const fem::SrmTrial& trial : result.trials) iterations += trial.iterations;
  report(state, result.n_dofs, iterations, result.elapsed_s);
  state.counters["fos"] = result.fos;
  state.counters["trials"] = static_cast<double>(result.trials.size());
}
BENCHMARK(GriffithsLane)->Arg(0)->Arg(2000)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

// The 12 m two-layer cut of benchmarks/perf/two-layer-cut.toml (1 m mesh,
// 48 074 DOFs) as `slopelab srm` runs it: range(0) = 0 starts around the
// LEM FOS (the case gives no bracket), 1 from srm.bracket = [0.8, 2.5].
void TwoLayerCut(benchmark::State& state) {
  core::Case study_case = core::read_case(std::string(SLOPELAB_SOURCE_DIR) + "/benchmarks/perf/two-layer-cut.toml");
  const core::Dry dry;
  if (state.range(0) == 1) study_case.srm->bracket = {0.8, 2.5}, study_case.srm->bracket_given = true;
  fem::SrmResult result;
  for (auto _ : state) result = fem::run_strength_reduction(coupling::with_starting_bracket(study_case, dry).study_case, dry, {});
  report(state, result.n_dofs, result.newton_iterations, result.elapsed_s);
  state.counters["fos"] = result.fos;
  state.counters["trials"] = static_cast<double>(result.trials.size());
}
BENCHMARK(TwoLayerCut)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

// The CI set-up of tests/fem/test_strip_footing.cc: undrained rough footing,
// 2 m triangles, three edge refinements, B-bar, 24 settlement steps.
void UndrainedFooting(benchmark::State& state) {
  core::Case study_case = verification_case("footing-prandtl-undrained");
  study_case.footing->fem.mesh_size = 2.0;
  study_case.footing->fem.integration = "bbar";
  study_case.footing->steps = 24;
  study_case.footing->settlement = 0.06;
  const core::Dry dry;
  fem::FootingResult result;
  for (auto _ : state) result = fem::run_strip_footing(study_case, dry, {});
  report(state, result.n_dofs, result.newton_iterations, result.elapsed_s);
  state.counters["q_u_over_c"] = result.bearing_capacity.q_u / 100e3;
}
BENCHMARK(UndrainedFooting)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

// MPI (which deal.II needs even serially) may be started once per process.
int main(int argc, char** argv) {
  const fem::MpiSession session;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
