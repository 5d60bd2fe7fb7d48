// The plan's fields come from what its stages declare: every interface choice the scene reader
// accepts gives a plan whose stages read only fields a stage writes, and a plan whose stage
// reads a field no stage writes is refused when it is made.
#include "core/plan.hpp"
#include "scene/schema.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace tensio {
namespace {

using tensio::test::expect_refused;
using tensio::test::write_scene;

const std::string drop = "[geometry]\nshape = \"disk\"\nradius = 1.7e-3\ndx = 1.0e-4\n"
                         "[run]\nt_end = 0.01\n[fluid]\nsigma = 0.072\n"
                         "[surface_tension]\nmethod = \"custom\"\n";

const std::vector<std::string>& choices(const char* path) {
  return find_key(path)->choices;
}

// Every combination of detection, normals, curvature (where at), delta, band and force, as the
// schema lists them: the accepted ones make a plan (make_plan throws where a stage reads a
// field that no stage writes), and each writes its force's inputs.
TEST(Plan, EveryAcceptedInterfaceChoiceReadsOnlyWrittenFields) {
  const std::string file = write_scene("every_choice", drop);
  int accepted = 0, refused = 0;
  for (const auto& detection : choices("surface_tension.detection"))
    for (const auto& with : choices("detection.combined_with")) {
      if (detection != "combined" && with != choices("detection.combined_with").front())
        continue;
      for (const auto& normals : choices("surface_tension.normals"))
        for (const auto& delta : choices("surface_tension.delta"))
          for (const auto& band : choices("surface_tension.band"))
            for (const auto& force : choices("surface_tension.force")) {
              std::vector<std::vector<std::string>> curvatures = {{}};
              if (force == "csf") {
                curvatures.clear();
                for (const auto& curvature : choices("surface_tension.curvature"))
                  for (const auto& at : choices("surface_tension.curvature_at"))
                    curvatures.push_back({"surface_tension.curvature=" + curvature,
                                          "surface_tension.curvature_at=" + at});
              }
              for (const auto& curvature : curvatures) {
                std::vector<std::string> set = {
                    "surface_tension.detection=" + detection, "surface_tension.normals=" + normals,
                    "surface_tension.delta=" + delta, "surface_tension.band=" + band,
                    "surface_tension.force=" + force};
                if (detection == "combined")
                  set.push_back("detection.combined_with=" + with);
                set.insert(set.end(), curvature.begin(), curvature.end());
                Scene scene;
                try {
                  scene = load_scene(file, set);
                } catch (const SceneError&) {
                  ++refused;
                  continue;
                }
                ++accepted;
                std::string joined;
                for (const auto& s : set)
                  joined += s + " ";
                SCOPED_TRACE(joined);
                Plan plan;
                ASSERT_NO_THROW(plan = make_plan(scene));
                for (const char* f : {"nhat", "delta", "band"})
                  EXPECT_TRUE(plan.has_field(f)) << f;
                EXPECT_EQ(plan.has_field("curvature"), force == "csf");
              }
            }
    }
  EXPECT_GT(accepted, 100);
  EXPECT_GT(refused, 100);
}

// The cover-vector normals are -b_i of the cover vector that only the cover-vector detection
// computes: with another detection they had no input (the field was never written, and the
// force was zero), and are refused, naming both keys.
TEST(Plan, CoverVectorNormalsNeedTheCoverVectorDetection) {
  const std::vector<std::string> rest = {
      "surface_tension.normals=cover_vector", "surface_tension.curvature=morris",
      "surface_tension.delta=inverse_dx", "surface_tension.band=surface"};
  for (const char* detection : {"kernel_summation", "disk_sectors"}) {
    auto set = rest;
    set.push_back(std::string("surface_tension.detection=") + detection);
    expect_refused(std::string("cover_normals_") + detection, drop, set,
                   "surface_tension.normals and surface_tension.detection: cover_vector normals "
                   "are -b_i of the cover vector");
  }
  auto combined = rest;
  combined.push_back("surface_tension.detection=combined");
  combined.push_back("detection.combined_with=disk_sectors");
  expect_refused("cover_normals_combined", drop, combined, "not combined with disk_sectors");
  combined.back() = "detection.combined_with=cover_vector";
  const Plan plan = make_plan(tensio::test::scene_from_text("cover_normals_ok", drop, combined));
  EXPECT_TRUE(plan.has_field("cover"));
}

// A stage that reads a derived field no stage writes is an error when the plan is made, naming
// the stage and the field; the fields are those written, in the order of their first write.
TEST(Plan, AFieldReadButNeverWrittenIsRefused) {
  Plan plan;
  plan.setup = {
      {StageId::binning, "binning", ""},
      {StageId::equation_of_state, "equation_of_state", "", {}, {{"p", FieldKind::scalar}}},
      {StageId::momentum, "momentum", "", {"p", "volume"}}};
  try {
    derive_fields(plan);
    ADD_FAILURE() << "a read of an unwritten field was accepted";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("stage momentum reads the field 'volume'"),
              std::string::npos)
        << e.what();
  }
  plan.setup[1].writes.push_back({"volume", FieldKind::scalar, false});
  plan.step = {{StageId::continuity_density,
                "continuity_density",
                "",
                {"volume"},
                {{"drho", FieldKind::scalar, false}, {"p", FieldKind::scalar}}}};
  derive_fields(plan);
  ASSERT_EQ(plan.fields.size(), 3u);
  EXPECT_EQ(plan.fields[0].name, "p");
  EXPECT_EQ(plan.fields[1].name, "volume");
  EXPECT_EQ(plan.fields[2].name, "drho");
}

} // namespace
} // namespace tensio
