// The limits of docs/reliability.md: what a case would need in memory,
// estimated from its input and refused beyond the machine; absurd but
// valid inputs that either run or are refused with a reason.
#include <gtest/gtest.h>

#include <string>

#include "../case_error_support.h"
#include "core/case.h"
#include "core/memory_estimate.h"
#include "core/section.h"

using namespace slopelab::core;

namespace {

// A 100 m x 10 m rectangle of soil (1000 m2).
std::string rectangle(const std::string& tables) {
  return R"(title = "rectangle"
[[materials]]
name = "clay"
unit_weight = 20.0
cohesion = 10.0
friction_angle = 20.0
youngs_modulus = 1e5
poisson_ratio = 0.3
[geometry]
surface = [[0.0, 10.0], [100.0, 10.0]]
base = 0.0
[[geometry.layers]]
material = "clay"
)" + tables;
}

}  // namespace

TEST(MemoryEstimate, SphParticlesAreTheAreaOverTheSpacingSquaredPlusTheBoundary) {
  const Case study_case = read_case_text(rectangle("[sph]\ndx = 0.1\n"), "rectangle.toml");
  const MemoryEstimate estimate = sph_memory_estimate(study_case);
  // 1000 m2 / 0.01 m2 soil particles, three rows along the base and both sides.
  EXPECT_NEAR(estimate.count, 1e5 + 3.0 * (100.0 + 20.0) / 0.1, 1e-6);
  EXPECT_NEAR(estimate.bytes, process_base_bytes + estimate.count * sph_bytes_per_particle, 1.0);
  EXPECT_EQ(estimate.key, "sph.dx");
}

TEST(MemoryEstimate, FeDofsGrowWithTheDegreeSquared) {
  const Case study_case = read_case_text(rectangle("[srm]\n[srm.fem]\nmesh_size = 1.0\ndegree = 2\n"), "r.toml");
  const MemoryEstimate estimate =
      fe_mechanics_memory_estimate(study_case, study_case.srm->fem, study_case.srm->source_line, "srm.fem");
  EXPECT_NEAR(estimate.count, 2.0 * 1000.0 * 4.0, 1e-9);  // 1000 cells, 4 nodes each at degree 2, 2 DoFs per node
}

TEST(MemoryEstimate, ACaseAboveTheMachineIsRefusedWithTheEstimateAndTheLimit) {
  const Case study_case = read_case_text(rectangle("[sph]\ndx = 0.1\n"), "rectangle.toml");
  const auto estimates = memory_estimates(study_case, "runout", "sph");
  ASSERT_EQ(estimates.size(), 1u);
  EXPECT_NO_THROW(refuse_beyond_memory(study_case, estimates, 1e12));
  try {
    refuse_beyond_memory(study_case, estimates, 1e8);  // a machine of 100 MB
    FAIL() << "not refused";
  } catch (const CaseError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("rectangle.toml:14:1: sph.dx: the SPH model would have about"), std::string::npos)
        << message;
    EXPECT_NE(message.find("this machine has 0.1 GB (a run may use at most 90 % of it, 0.09 GB)"),
              std::string::npos)
        << message;
  }
  EXPECT_GT(machine_memory_bytes(), 1e8);
}

TEST(AbsurdInputs, AGridOfAThousandCubedCirclesIsRefusedWithAReason) {
  const auto errors = slopelab::testing::case_errors(
      rectangle("[lem]\nmethods = [\"bishop\"]\n[lem.search]\ngrid = { x = [40.0, 60.0], y = [20.0, 40.0], nx = 1000, "
                "ny = 1000, radii = 1000 }\n"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("lem.search.grid.radii: nx x ny x radii = 1e+09 circles, more than the 1e+08"),
            std::string::npos)
      << errors[0];
}

TEST(AbsurdInputs, TwoThousandStackedLayersMakeAValidSection) {
  // Each pair of layers used to be intersected exactly (quadratic: 10^4
  // layers took minutes); only layers whose boxes share area are now.
  const int n = 2000;
  std::vector<Material> materials(1);
  materials[0].name = "clay";
  std::vector<LayerSpec> layers(n);
  for (int k = 0; k + 1 < n; ++k) {
    const double y = 10.0 * (n - 1 - k) / n;
    layers[k].bottom = std::vector<Point>{{0.0, y}, {100.0, y}};
  }
  const Section section({{0.0, 10.0}, {100.0, 10.0}}, 0.0, layers, materials);
  EXPECT_EQ(section.n_layers(), static_cast<std::size_t>(n));
  double area = 0.0;
  for (const LayerPolygon& polygon : section.polygons()) area += polygon.area;
  EXPECT_NEAR(area, 1000.0, 1e-6);
}
