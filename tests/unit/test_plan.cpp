// The plan's fields come from what its stages declare: every interface choice the scene reader
// accepts gives a plan whose stages read only fields a stage writes, and a plan whose stage
// reads a field no stage writes is refused when it is made. The typed Views are bound from the
// same table: every field once, each with a View of its kind, and the analysis fields by the
// names the plan allocated.
#include "core/analysis_fields.hpp"
#include "core/plan.hpp"
#include "core/step_fields.hpp"
#include "scene/schema.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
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

// Every combination of detection, normals, curvature (where at), delta (but with the balanced
// force), band and force, as the schema lists them: the accepted ones make a plan (make_plan
// throws where a stage reads a field that no stage writes), and each writes its force's inputs.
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
              // the balanced force has no delta: its combinations are made once
              const bool balanced = force == "balanced";
              if (balanced && delta != choices("surface_tension.delta").front())
                continue;
              std::vector<std::vector<std::string>> curvatures = {{}};
              if (force != "css") {
                curvatures.clear();
                for (const auto& curvature : choices("surface_tension.curvature"))
                  for (const auto& at : choices("surface_tension.curvature_at"))
                    curvatures.push_back({"surface_tension.curvature=" + curvature,
                                          "surface_tension.curvature_at=" + at});
              }
              for (const auto& curvature : curvatures) {
                std::vector<std::string> set = {
                    "surface_tension.detection=" + detection, "surface_tension.normals=" + normals,
                    "surface_tension.band=" + band, "surface_tension.force=" + force};
                if (!balanced)
                  set.push_back("surface_tension.delta=" + delta);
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
                for (const char* f : {"nhat", "band"})
                  EXPECT_TRUE(plan.has_field(f)) << f;
                EXPECT_EQ(plan.has_field("delta"), !balanced);
                EXPECT_EQ(plan.has_field("curvature"), force != "css");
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

// The correction matrix and the normals run on the particles that read them, which they read of
// their own particles only (no halo refresh): for the transition band, and for the surface band
// with shifting, those the near_surface stage finds before the correction matrix; for the surface
// band the surface particles; for the filter band every particle.
TEST(Plan, TheNormalsRunOnTheBandsCandidates) {
  const auto plan_of = [](const std::string& band, const std::string& shifting = "none") {
    return make_plan(tensio::test::scene_from_text(
        "band_" + band, drop,
        {"surface_tension.detection=kernel_summation",
         "surface_tension.normals=color_gradient_corrected", "surface_tension.curvature=sirotkin",
         "surface_tension.delta=gradient", "surface_tension.band=" + band,
         "shifting.method=" + shifting}));
  };
  // the stages near_surface, correction_matrix, normals and band of a plan (null where absent)
  const auto stages = [](const Plan& plan) {
    std::vector<const Stage*> found;
    for (const char* name : {"near_surface", "correction_matrix", "normals", "band"}) {
      const auto s = std::find_if(plan.step.begin(), plan.step.end(),
                                  [&](const Stage& stage) { return stage.name == name; });
      found.push_back(s == plan.step.end() ? nullptr : &*s);
    }
    return found;
  };
  using Names = std::vector<std::string>;
  const Plan transition = plan_of("transition");
  const auto t = stages(transition);
  ASSERT_TRUE(t[0] && t[1] && t[2] && t[3]);
  EXPECT_LT(t[0], t[1]);
  EXPECT_EQ(t[0]->reads, Names{"surface"});
  EXPECT_EQ(t[1]->reads_own, Names{"near_surface"});
  EXPECT_EQ(t[2]->reads_own, Names{"near_surface"});
  EXPECT_EQ(t[3]->reads_own, (Names{"near_surface", "nhat"}));
  EXPECT_TRUE(t[3]->reads.empty());
  const Plan surface = plan_of("surface");
  const auto s = stages(surface);
  ASSERT_TRUE(!s[0] && s[1] && s[2] && s[3]);
  EXPECT_EQ(s[2]->reads_own, Names{"surface"});
  EXPECT_EQ(s[3]->reads_own, (Names{"surface", "nhat"}));
  // the shifting moves the particles within r_c of a surface particle along their normals
  const Plan shifted = plan_of("surface", "fickian");
  const auto h = stages(shifted);
  ASSERT_TRUE(h[0] && h[1] && h[2] && h[3]);
  EXPECT_EQ(h[1]->reads_own, Names{"near_surface"});
  EXPECT_EQ(h[2]->reads_own, Names{"near_surface"});
  EXPECT_EQ(h[3]->reads_own, (Names{"surface", "nhat"}));
  const Plan filter = plan_of("filter");
  const auto f = stages(filter);
  ASSERT_TRUE(!f[0] && f[1] && f[2] && f[3]);
  EXPECT_TRUE(f[1]->reads_own.empty());
  EXPECT_TRUE(f[2]->reads_own.empty());
  EXPECT_FALSE(filter.has_field("near_surface"));
}

// The pair_kernel stage follows every binning, and every stage that reads the pairs' kernel
// (kernels/pair_kernel.hpp) reads it at the positions and on the list it was computed for: walking
// back from the stage through the steps (which repeat), a pair_kernel stage comes before any
// stage that moves the particles or rebuilds the list. It keeps W_ij where a step computes a
// colour. The analyses (the dam break's snapshots, the static disk) take their own.
TEST(Plan, ThePairsKernelIsReadAtThePositionsItWasComputedFor) {
  const std::string cases = std::string(TENSIO_SOURCE_DIR) + "/cases/";
  const auto check = [](const Plan& plan, const std::string& name) {
    for (const auto* stages : {&plan.setup, &plan.step})
      for (std::size_t k = 0; k < stages->size(); ++k)
        if ((*stages)[k].id == StageId::binning) {
          ASSERT_TRUE(k + 1 < stages->size() && (*stages)[k + 1].id == StageId::pair_kernel)
              << name << ": " << (*stages)[k].name << " " << k;
        }
    // the setup, then two steps: a stage of the second step reads what the first left
    std::vector<const Stage*> run;
    for (const auto* stages : {&plan.setup, &plan.step, &plan.step, &plan.output})
      for (const Stage& s : *stages)
        run.push_back(&s);
    const std::size_t second = plan.setup.size() + plan.step.size();
    for (std::size_t k = second; k < run.size(); ++k) {
      const StageId id = run[k]->id;
      if (id != StageId::colour && id != StageId::correction_matrix && id != StageId::normals &&
          id != StageId::momentum && id != StageId::continuity_density)
        continue;
      std::size_t back = k;
      while (back > 0 && run[back - 1]->id != StageId::pair_kernel) {
        const StageId earlier = run[--back]->id;
        EXPECT_TRUE(earlier != StageId::drift && earlier != StageId::shifting &&
                    earlier != StageId::binning)
            << name << ": " << run[k]->name << " reads the pairs' kernel after " << run[back]->name;
      }
      EXPECT_GT(back, 0u) << name << ": " << run[k]->name;
    }
  };
  const Plan drop_plan = make_plan(tensio::test::scene_from_text(
      "pairs_drop", drop, {"surface_tension.method=A", "shifting.method=fickian"}));
  check(drop_plan, "drop with shifting");
  EXPECT_TRUE(keeps_pair_values(drop_plan));
  const Plan dam = make_plan(load_scene(cases + "dam_break.toml"));
  check(dam, "dam break");
  EXPECT_FALSE(keeps_pair_values(dam)); // its snapshots' detection analysis takes its own
  const Plan sessile = make_plan(load_scene(cases + "sessile_drop.toml"));
  check(sessile, "sessile drop");
  const Plan plain = make_plan(tensio::test::scene_from_text(
      "pairs_plain", drop, {"surface_tension.method=none", "fluid.sigma=0"}));
  check(plain, "no surface tension");
  EXPECT_FALSE(keeps_pair_values(plain));
  const Plan disk = make_plan(load_scene(cases + "static_disk.toml"));
  EXPECT_FALSE(disk.has_stage(StageId::pair_kernel)); // the analysis takes its own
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

// Every entry of the step field table is bound once, to a View of its kind, and a plan with every
// field allocated leaves none of them empty.
TEST(StepFields, EveryFieldOfTheTableIsBoundOnceWithItsKind) {
  StepFields<2> fields;
  std::set<int> seen;
  fields.for_each([&](StepField f, auto& view) {
    using View = std::decay_t<decltype(view)>;
    EXPECT_TRUE(seen.insert(static_cast<int>(f)).second) << step_field_entry(f).name;
    EXPECT_EQ(kind_of_view<View>(), step_field_entry(f).kind) << step_field_entry(f).name;
  });
  EXPECT_EQ(seen.size(), std::size(step_field_table));

  Particles<2> p;
  p.allocate_state(3);
  std::vector<FieldSpec> all;
  for (const auto& e : step_field_table)
    all.push_back({e.name, e.kind, e.output});
  p.allocate_derived(all);
  StepFields<2> bound = bind_step_fields(p);
  int empty = 0;
  bound.for_each([&](StepField, auto& view) { empty += view.data() == nullptr ? 1 : 0; });
  EXPECT_EQ(empty, 0);
  // a plan without a field leaves its View empty
  Particles<2> none;
  none.allocate_state(3);
  EXPECT_EQ(bind_step_fields(none).colour.data(), nullptr);
}

// The analysis stages bind every field the plan allocated for them, by the plan's names, and a
// missing one is an error when they are bound, not when a stage runs.
TEST(AnalysisFields, BindEveryFieldThePlanAllocates) {
  Particles<2> p;
  p.allocate_state(3);
  p.allocate_derived(interface_analysis_fields());
  const InterfaceAnalysisFields<2> f = bind_interface_analysis(p);
  for (const auto& view : f.detection.surface)
    EXPECT_NE(view.data(), nullptr);
  for (std::size_t k = 0; k < std::size(normals::schemes); ++k) {
    EXPECT_NE(f.normal[k].data(), nullptr);
    EXPECT_NE(f.nhat[k].data(), nullptr);
  }
  for (std::size_t k = 0; k < std::size(curvature::formulas); ++k) {
    EXPECT_NE(f.curvature[k].data(), nullptr);
    EXPECT_NE(f.curvature_prescribed[k].data(), nullptr);
  }
  for (const auto& view : f.delta)
    EXPECT_NE(view.data(), nullptr);
  EXPECT_NE(f.nhat_prescribed.data(), nullptr);
  EXPECT_NE(f.band_all.data(), nullptr);
  EXPECT_EQ(f.detection.surface_of(DetectionMethod::kernel_summation).data(),
            p.index("surface_kernel_summation").data());

  Particles<2> detection_only;
  detection_only.allocate_state(3);
  detection_only.allocate_derived(detection_analysis_fields());
  EXPECT_NO_THROW(bind_detection_analysis(detection_only));
  EXPECT_THROW(bind_interface_analysis(detection_only), std::logic_error);
}

} // namespace
} // namespace tensio
