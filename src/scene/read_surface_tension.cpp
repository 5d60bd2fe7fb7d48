// The [surface_tension], [detection] and [normals] sections: the method, its preset ingredients
// (src/scene/methods_table.hpp) or a custom choice, and the rules between them.
#include "scene/sections.hpp"

#include "scene/methods_table.hpp"
#include "scene/schema.hpp"

#include <string>

namespace tensio {

namespace {

// A preset's ingredients (src/scene/methods_table.hpp); custom and none keep the scene's, with
// lambda = 1 (the schema's "custom: 1").
void apply_preset(SurfaceTension& t) {
  t.coefficient = 1.0;
  for (const Preset& p : presets)
    if (t.method == p.name) {
      t.detection = p.detection;
      t.normals = p.normals;
      t.curvature = p.curvature;
      t.delta = p.delta;
      t.band = p.band;
      t.coefficient = p.coefficient;
      t.force = p.force;
    }
}

} // namespace

void read_surface_tension(Reader& r, Scene& s) {
  SurfaceTension& t = s.surface_tension;
  t.method = r.string("surface_tension.method");
  const char* ingredients[] = {"surface_tension.normals", "surface_tension.curvature",
                               "surface_tension.delta", "surface_tension.band"};
  if (t.method == "none") {
    if (s.sigma > 0.0 && s.reference != "static_disk")
      r.fail_pair("fluid.sigma", "surface_tension.method",
                  "sigma > 0 has no effect without a surface-tension method");
    for (const char* section : {"surface_tension.", "detection.", "normals."})
      for (const auto& k : scene_keys())
        if (k.path.rfind(section, 0) == 0 && k.path != "surface_tension.method" && r.has(k.path) &&
            s.reference != "static_disk")
          r.fail_pair(k.path, "surface_tension.method", "has no effect with method = \"none\"");
  } else {
    if (!(s.sigma > 0.0))
      r.fail_pair("fluid.sigma", "surface_tension.method",
                  "a surface-tension method needs sigma > 0");
    if (!s.integrate)
      r.fail_pair("surface_tension.method", "run.integrate",
                  "a surface-tension force needs time integration");
  }
  // the schema's "custom: csf" (method none has no force; a preset sets its own below)
  t.force = r.string_or("surface_tension.force", "csf");
  apply_preset(t);
  if (t.method == "custom") {
    for (const char* k : ingredients) {
      const std::string key = k;
      const bool needed = (t.needs_curvature() || key != "surface_tension.curvature") &&
                          (t.needs_delta() || key != "surface_tension.delta");
      if (!r.has(k) && needed)
        r.fail_pair(k, "surface_tension.method", "is required with method = \"custom\"");
    }
    t.detection = "kernel_summation";
  } else if (t.method != "none") {
    for (const char* k : ingredients)
      if (r.has(k))
        r.fail_pair(k, "surface_tension.method",
                    "is set by method = \"" + t.method +
                        "\"; choose the ingredients with method = \"custom\"");
    if (r.has("surface_tension.force"))
      r.fail_pair("surface_tension.force", "surface_tension.method",
                  "is set by method = \"" + t.method +
                      "\"; choose the force with method = \"custom\"");
  }
  t.artificial_stress = r.number("surface_tension.artificial_stress");
  if (t.force != "css" && r.has("surface_tension.artificial_stress"))
    r.fail_pair("surface_tension.artificial_stress", "surface_tension.force",
                "only the css force has an artificial stress");
  if (t.force == "css" && t.artificial_stress > 0.0 && !(s.support_over_dx > 1.0))
    r.fail_pair("surface_tension.artificial_stress", "kernel.support_over_dx",
                "the artificial stress is scaled by W(dx), which vanishes at r_c <= dx: give r_c > "
                "dx or artificial_stress = 0");
  if (t.force == "css")
    for (const char* k : {"surface_tension.curvature", "surface_tension.curvature_at"})
      if (r.has(k))
        r.fail_pair(k, "surface_tension.force",
                    "has no effect with the css force, the divergence of a stress, which needs "
                    "no curvature");
  if (t.force == "balanced")
    for (const char* k : {"surface_tension.delta", "surface_tension.coefficient",
                          "surface_tension.normalise_delta"})
      if (r.has(k))
        r.fail_pair(k, "surface_tension.force",
                    "has no effect with the balanced force, whose delta is the pressure "
                    "operator's sum");
  t.detection = r.string_or("surface_tension.detection", t.detection);
  t.normals = r.string_or("surface_tension.normals", t.normals);
  t.curvature = r.string_or("surface_tension.curvature", t.curvature);
  t.delta = r.string_or("surface_tension.delta", t.delta);
  t.band = r.string_or("surface_tension.band", t.band);
  t.curvature_at = r.string("surface_tension.curvature_at");
  t.balanced_curvature = r.string("surface_tension.balanced_curvature");
  if (t.force != "balanced" && r.has("surface_tension.balanced_curvature"))
    r.fail_pair("surface_tension.balanced_curvature", "surface_tension.force",
                "only the balanced force averages the curvature");
  t.coefficient = r.number_or("surface_tension.coefficient", t.coefficient);
  t.normalise_delta = r.boolean_or("surface_tension.normalise_delta", t.force == "css");
  if (t.normalise_delta && r.has("surface_tension.coefficient"))
    r.fail_pair("surface_tension.coefficient", "surface_tension.normalise_delta",
                std::string("lambda is computed when the delta is normalised") +
                    (r.has("surface_tension.normalise_delta")
                         ? ""
                         : " (the css force normalises it unless normalise_delta = false)") +
                    ": give one or the other");
  t.allow_correction_matrix = r.boolean("surface_tension.allow_correction_matrix");
  t.threshold = r.number("detection.threshold");
  t.candidate_threshold = r.number("detection.candidate_threshold");
  t.cone_angle = r.number("detection.cone_angle");
  t.sector_radius_over_rc = r.number("detection.sector_radius_over_rc");
  t.sectors = static_cast<int>(r.integer("detection.sectors"));
  t.combined_with = r.string("detection.combined_with");
  t.epsilon_dx = r.number("normals.epsilon_dx");
  if ((s.reference == "laplace" || s.reference == "oscillating_drop") && !t.active())
    r.fail_pair("case.reference", "surface_tension.method",
                "the " + s.reference + " reference measures a surface-tension method");
  if (!t.active())
    return;

  if (r.has("detection.combined_with") && t.detection != "combined")
    r.fail_pair("detection.combined_with", "surface_tension.detection",
                "only used by detection = \"combined\"");
  if (r.has("detection.sectors") && s.dimension == 3)
    r.fail_pair("detection.sectors", "case.dimension",
                "3D disk sectors use the 26 directions of a cube");
  const bool no_surface_set = t.detection == "none";
  if (no_surface_set && t.normals == "cover_vector")
    r.fail_pair("surface_tension.normals", "surface_tension.detection",
                "cover_vector normals need a surface set");
  if (!no_surface_set && t.normals == "cover_vector" && !t.computes_cover_vector())
    r.fail_pair("surface_tension.normals", "surface_tension.detection",
                "cover_vector normals are -b_i of the cover vector that detection = "
                "\"cover_vector\" computes (or \"combined\" with detection.combined_with = "
                "\"cover_vector\"), not " +
                    t.detection + (t.detection == "combined" ? " with " + t.combined_with : ""));
  if (no_surface_set && t.normals == "ordoubadi")
    r.fail_pair("surface_tension.normals", "surface_tension.detection",
                "ordoubadi images are made from the surface set");
  if (no_surface_set && t.band != "filter")
    r.fail_pair("surface_tension.band", "surface_tension.detection",
                "a " + t.band + " band is made from the surface set");
  if (t.balanced_curvature == "surface") {
    if (no_surface_set)
      r.fail_pair("surface_tension.balanced_curvature", "surface_tension.detection",
                  "the surface particles' curvature needs a surface set");
    else if (t.band == "filter")
      r.fail_pair("surface_tension.balanced_curvature", "surface_tension.band",
                  "a filter band need not hold a surface particle within r_c of each of its "
                  "particles: use a transition band");
    else if (t.band == "surface")
      r.fail_pair("surface_tension.balanced_curvature", "surface_tension.band",
                  "a surface band holds surface particles only, so \"surface\" averages what "
                  "\"band\" does: use a transition band");
  }
  if (no_surface_set && t.curvature_at == "interface")
    r.fail_pair("surface_tension.curvature_at", "surface_tension.detection",
                "the depth below the interface is measured from the surface set");
  if (no_surface_set && t.curvature == "surface_fit")
    r.fail_pair("surface_tension.curvature", "surface_tension.detection",
                "the surface fit runs through the surface particles");
  if (t.curvature == "surface_fit" && !(t.force == "balanced" && t.balanced_curvature == "surface"))
    r.fail_pair("surface_tension.curvature",
                t.force == "balanced" ? "surface_tension.balanced_curvature"
                                      : "surface_tension.force",
                "the surface fit's curvature is zero where a particle's support holds too few "
                "surface particles: it serves the balanced force with balanced_curvature = "
                "\"surface\", which reads it on the surface particles only");
  if (t.curvature == "surface_fit" && t.curvature_at == "interface")
    r.fail_pair("surface_tension.curvature_at", "surface_tension.curvature",
                "the surface fit gives the interface's curvature already (half a spacing beyond "
                "the surface particles)");
  if (no_surface_set && t.needs_delta() && t.delta != "gradient")
    r.fail_pair("surface_tension.delta", "surface_tension.detection",
                "the " + t.delta + " delta is made from the surface set");
  if (t.needs_delta() && t.delta == "gradient" && t.normals == "cover_vector")
    r.fail_pair("surface_tension.delta", "surface_tension.normals",
                "the gradient delta needs |n| of a colour-gradient scheme, not a cover vector");
  if (!t.allow_correction_matrix) {
    if (t.curvature == "sirotkin")
      r.fail_pair("surface_tension.curvature", "surface_tension.allow_correction_matrix",
                  "sirotkin curvature needs the correction matrix");
    if (t.normals == "color_gradient_corrected")
      r.fail_pair("surface_tension.normals", "surface_tension.allow_correction_matrix",
                  "corrected normals need the correction matrix");
  }
}

} // namespace tensio
