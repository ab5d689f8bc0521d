// The SPH shaking table (sph/analyses/shaking_table.h) on a coarse model of
// the GEOMATE paper's Masa-soil slope (0.5 m high, 45°, in a 1 m box with
// free-roller walls): a motion far below what the slope can carry leaves it
// where it was, a strong one makes it fail with a failure band; the table
// ends where the motion's integral says; the sensors and their errors; a
// stopped and resumed run reproduces the uninterrupted one bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/case.h"
#include "sph/analyses/checkpoint.h"
#include "sph/analyses/shaking_table.h"
#include "../case_error_support.h"
#include "../test_support.h"

namespace fs = std::filesystem;
using namespace slopelab;

namespace {

// A 5 Hz sine of `amplitude` g (ramped over 2 of its cycles) on the slope,
// with a horizontal sensor on the face and a vertical one on the crest.
std::string shaking_case(const std::string& amplitude, const std::string& extra_seismic = "") {
  return R"(title = "coarse shaking-table slope"
[[materials]]
name = "Masa soil"
unit_weight = 16.48
cohesion = 0.78
friction_angle = 22.56
dilatancy_angle = 0.0
youngs_modulus = 2570.0
poisson_ratio = 0.33

[geometry]
surface = [[0.0, 0.5], [0.4, 0.5], [0.9, 0.0005], [1.0, 0.0005]]
base = 0.0
[[geometry.layers]]
material = "Masa soil"

[sph]
dx = 0.04
cfl = 0.2
output_interval = 0.02
checkpoint_interval = 0.25
walls = ["left", "right"]

[earthquake]
sine = { amplitude = )" + amplitude + R"(, frequency = 5.0, cycles = 6, ramp_cycles = 2 }
baseline_correction = "linear"

[seismic]
sph_after_time = 0.3
failure_interval = 0.4
)" + extra_seismic + R"(
[[seismic.sensors]]
name = "face, mid-height"
x = 0.65
y = 0.25
[[seismic.sensors]]
name = "crest"
x = 0.3
y = 0.5
direction = "vertical"
)";
}

sph::ShakingResult shake(const std::string& amplitude) {
  return sph::run_shaking_table(core::read_case_text(shaking_case(amplitude), "shaking.toml"), {});
}

}  // namespace

// k_y of this slope is about 0.1 (its static FOS is near 1.2): at 0.01 g it
// stays put, at 0.5 g it fails through its toe.
TEST(ShakingTable, WeakMotionLeavesTheSlopeStrongMotionFailsIt) {
  const sph::ShakingResult weak = shake("0.01");
  const sph::ShakingResult strong = shake("0.5");
  EXPECT_LT(weak.final_max_displacement, 2e-3) << "weak motion";
  EXPECT_LT(std::abs(weak.final_crest_settlement), 1e-3);
  EXPECT_GT(strong.final_crest_settlement, 0.01);
  EXPECT_GT(strong.final_max_displacement, 0.02);
  std::size_t band_particles = 0;
  for (const sph::FailureBand& band : strong.bands) band_particles += band.particles;
  EXPECT_GT(band_particles, 10u);
  std::size_t weak_band_particles = 0;
  for (const sph::FailureBand& band : weak.bands) weak_band_particles += band.particles;
  EXPECT_EQ(weak_band_particles, 0u);
  // The face sensor moves towards the toe (+x), the crest one down.
  ASSERT_EQ(strong.sensors.size(), 2u);
  EXPECT_GT(strong.sensors[0].displacement.back(), 0.005);
  EXPECT_LT(strong.sensors[1].displacement.back(), -0.005);
  EXPECT_EQ(strong.sensors[0].displacement.size(), strong.history.size());
}

// With the linear baseline correction the table comes back to rest where it
// started: the box ends at d = 0, and it moved as the sine's integral says
// (peak travel about A/ω² for a 5 Hz sine of 0.5 g: 5 mm).
TEST(ShakingTable, TableEndsWhereTheMotionSays) {
  const sph::ShakingResult strong = shake("0.5");
  EXPECT_NEAR(strong.final_table_displacement, 0.0, 1e-12);
  EXPECT_NEAR(strong.history.back().table_displacement, 0.0, 1e-12);
  const double omega = 2.0 * M_PI * 5.0, amplitude = 0.5 * core::standard_gravity;
  EXPECT_GT(strong.peak_table_displacement, 0.5 * amplitude / (omega * omega));
  EXPECT_LT(strong.peak_table_displacement, 2.0 * amplitude / (omega * omega));
  EXPECT_NEAR(strong.motion_duration, 1.2, 1e-9);
  EXPECT_NEAR(strong.simulated_time, 1.5, strong.time_step);
}

TEST(ShakingTable, SensorOutsideTheSoilIsAnInputError) {
  std::string text = shaking_case("0.1");
  text.replace(text.find("x = 0.65\ny = 0.25"), 17, "x = 0.95\ny = 0.40");
  const core::Case study_case = core::read_case_text(text, "shaking.toml");
  std::vector<std::string> errors;
  try {
    sph::run_shaking_table(study_case, {});
    ADD_FAILURE() << "a sensor outside the soil was accepted";
  } catch (const core::CaseError& error) {
    errors = error.messages();
  }
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("shaking.toml:"), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("seismic.sensors.x: sensor 'face, mid-height' at (0.95, 0.4) m"), std::string::npos)
      << errors[0];
}

TEST(ShakingTable, SensorKeysAreChecked) {
  std::string text = shaking_case("0.1");
  text.replace(text.find("direction = \"vertical\""), 22, "direction = \"diagonal\"");
  text += "[[seismic.sensors]]\nname = \"crest\"\nx = 0.2\ny = 0.5\n";
  const auto errors = slopelab::testing::case_errors(text);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_NE(errors[0].find("seismic.sensors[1].direction"), std::string::npos) << errors[0];
  EXPECT_NE(errors[1].find("sensor 'crest' is named twice"), std::string::npos) << errors[1];
}

TEST(ShakingTable, ResumedRunReproducesTheUninterruptedOne) {
  const core::Case study_case = core::read_case_text(shaking_case("0.5"), "shaking.toml");
  const fs::path folder = slopelab::testing::fresh_folder("shaking_resume");
  const sph::ShakingResult reference = sph::run_shaking_table(study_case, {});
  sph::ShakingOptions first;
  first.checkpoint_file = folder / "checkpoint.bin";
  first.stop_after_checkpoints = 3;
  EXPECT_THROW(sph::run_shaking_table(study_case, first), core::CheckpointInterrupted);
  sph::ShakingOptions second = first;
  second.stop_after_checkpoints = 0;
  second.resume = true;
  const sph::ShakingResult resumed = sph::run_shaking_table(study_case, second);
  EXPECT_NEAR(resumed.resumed_from, 0.75, 1e-3);
  EXPECT_EQ(resumed.steps, reference.steps);
  ASSERT_EQ(resumed.history.size(), reference.history.size());
  for (std::size_t k = 0; k < reference.history.size(); ++k) {
    EXPECT_EQ(resumed.history[k].crest_settlement, reference.history[k].crest_settlement) << "row " << k;
    EXPECT_EQ(resumed.history[k].table_displacement, reference.history[k].table_displacement) << "row " << k;
    EXPECT_EQ(resumed.sensors[0].displacement[k], reference.sensors[0].displacement[k]) << "row " << k;
  }
  ASSERT_EQ(resumed.bands.size(), reference.bands.size());
  for (std::size_t k = 0; k < reference.bands.size(); ++k)
    EXPECT_EQ(resumed.bands[k].particles, reference.bands[k].particles);
  EXPECT_EQ(resumed.final_particles, reference.final_particles);
}

// A periodic section must join up: the same ground elevation at both ends
// and a whole number of dx in its length (checked where the particles are
// built, with the [sph] line).
TEST(ShakingTable, PeriodicEndsMustMatch) {
  std::string text = shaking_case("0.1");
  text.replace(text.find("walls = [\"left\", \"right\"]"), 25, "walls = []\nperiodic = true");
  const core::Case sloping = core::read_case_text(text, "shaking.toml");
  auto message_of = [](const core::Case& study_case) {
    try {
      sph::run_shaking_table(study_case, {});
    } catch (const core::CaseError& error) {
      return error.messages().front();
    }
    return std::string("accepted");
  };
  EXPECT_NE(message_of(sloping).find("sph.periodic: the section's ends are at different ground elevations"),
            std::string::npos)
      << message_of(sloping);
  text.replace(text.find("surface = [[0.0, 0.5], [0.4, 0.5], [0.9, 0.0005], [1.0, 0.0005]]"), 64,
               "surface = [[0.0, 0.3], [1.01, 0.3]]");
  const core::Case odd_length = core::read_case_text(text, "shaking.toml");
  EXPECT_NE(message_of(odd_length).find("is not a whole number of dx"), std::string::npos) << message_of(odd_length);
}

// Mirror symmetry: the slope mirrored about x = 0.5 m (facing −x) and shaken
// by the reversed motion is the mirror image of the original: the same
// crest settlement, the horizontal sensors' displacements reversed, the
// vertical ones equal (to round-off: the particles are summed in another
// order).
TEST(ShakingTable, MirroredSlopeShakenInReverseIsTheMirrorImage) {
  const std::string original = shaking_case("0.4");
  std::string mirrored = original;
  mirrored.replace(mirrored.find("surface = [[0.0, 0.5], [0.4, 0.5], [0.9, 0.0005], [1.0, 0.0005]]"), 64,
                   "surface = [[0.0, 0.0005], [0.1, 0.0005], [0.6, 0.5], [1.0, 0.5]]");
  mirrored.replace(mirrored.find("[seismic]\n"), 10, "[seismic]\npolarity = \"reversed\"\n");
  mirrored.replace(mirrored.find("x = 0.65"), 8, "x = 0.35");
  mirrored.replace(mirrored.find("x = 0.3\n"), 7, "x = 0.7");
  const sph::ShakingResult right = sph::run_shaking_table(core::read_case_text(original, "right.toml"), {});
  const sph::ShakingResult left = sph::run_shaking_table(core::read_case_text(mirrored, "left.toml"), {});
  EXPECT_EQ(right.toe_direction, 1);
  EXPECT_EQ(left.toe_direction, -1);
  EXPECT_GT(right.final_crest_settlement, 0.005);
  EXPECT_NEAR(left.final_crest_settlement, right.final_crest_settlement, 1e-4 * right.final_crest_settlement);
  EXPECT_NEAR(left.final_crest_displacement, right.final_crest_displacement, 1e-4 * right.final_crest_displacement);
  EXPECT_NEAR(left.sensors[0].displacement.back(), -right.sensors[0].displacement.back(),
              1e-4 * std::abs(right.sensors[0].displacement.back()));
  EXPECT_NEAR(left.sensors[1].displacement.back(), right.sensors[1].displacement.back(),
              1e-4 * std::abs(right.sensors[1].displacement.back()));
}
