#include <gtest/gtest.h>

#include <cmath>

#include "core/case.h"

using namespace slopelab::core;

TEST(CaseReading, ConvertsToSI) {
  const Case c = read_case(std::string(SLOPELAB_SOURCE_DIR) + "/examples/acads-1a.toml");
  ASSERT_EQ(c.section.materials().size(), 1u);
  const Material& clay = c.section.materials()[0];
  EXPECT_DOUBLE_EQ(clay.unit_weight, 20000.0);
  EXPECT_DOUBLE_EQ(*clay.cohesion, 3000.0);
  EXPECT_NEAR(*clay.friction_angle, 19.6 * M_PI / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(c.section.base(), 20.0);
  EXPECT_EQ(c.section.surface().vertices().size(), 4u);
  ASSERT_TRUE(c.lem.has_value());
  EXPECT_EQ(c.lem->slices, 50);
  EXPECT_EQ(c.lem->search_kind, LemSettings::SearchKind::grid);
  EXPECT_EQ(c.lem->grid.nx, 20);
  EXPECT_EQ(c.water.source, WaterSettings::Source::dry);
  EXPECT_NE(c.input_json.find("\"clay\""), std::string::npos);
}

TEST(CaseReading, WaterLoadsAndDefaults) {
  const Case c = read_case_text(R"(
[[materials]]
name = "sand"
unit_weight = 18
cohesion = 0
friction_angle = 30
van_genuchten = { alpha = 1.0, n = 1.6, theta_r = 0.05, theta_s = 0.40 }
hydraulic_conductivity = 1e-5
[geometry]
surface = [[0, 10], [10, 10], [30, 20], [40, 20]]
base = 0
[[geometry.layers]]
material = "sand"
[water]
phreatic_surface = [[0, 8], [40, 15]]
unit_weight = 10.0
[[loads]]
x = [32, 38]
pressure = [10, 20]
)", "inline.toml");
  EXPECT_EQ(c.water.source, WaterSettings::Source::phreatic_surface);
  EXPECT_DOUBLE_EQ(c.water.unit_weight, 10000.0);
  ASSERT_EQ(c.loads.size(), 1u);
  EXPECT_DOUBLE_EQ(c.loads[0].pressure_start, 10000.0);
  EXPECT_DOUBLE_EQ(c.loads[0].pressure_end, 20000.0);
  const Material& sand = c.section.materials()[0];
  EXPECT_DOUBLE_EQ(sand.dilatancy_angle, 0.0);
  EXPECT_DOUBLE_EQ(std::get<slopelab::core::VanGenuchten>(sand.hydraulic("seepage").soil_water).n, 1.6);
  EXPECT_THROW(sand.stiffness("sph"), MissingMaterialData);
  try {
    sand.stiffness("sph");
  } catch (const MissingMaterialData& missing) {
    EXPECT_STREQ(missing.what(), "material 'sand' has no youngs_modulus (needed by sph)");
  }
  EXPECT_FALSE(c.lem.has_value());
  EXPECT_TRUE(c.configured_analyses().empty());
}
