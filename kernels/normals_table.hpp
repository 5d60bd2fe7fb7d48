#pragma once
// The normal schemes a scene may name (surface_tension.normals), with each one's kernel label and
// the description the schema gives it: the one list read by the schema, the stages' dispatch, the
// plan's analysis fields and the static-disk reference (kernels/normals.hpp implements them).
// Plain constants, no Kokkos: the scene library includes it too.
namespace tensio::normals {

enum class Scheme { color_gradient, color_gradient_corrected, russell, ordoubadi, cover_vector };

struct SchemeEntry {
  Scheme scheme;
  const char* name;
  const char* label;
  const char* description;
};

inline constexpr SchemeEntry schemes[] = {
    {Scheme::color_gradient, "color_gradient", "tensio::normals::color_gradient",
     "the colour gradient, eq. 8"},
    {Scheme::color_gradient_corrected, "color_gradient_corrected",
     "tensio::normals::color_gradient_corrected",
     "the colour gradient with the Bonet-Lok correction matrix, eq. 11"},
    {Scheme::russell, "russell", "tensio::normals::russell", "Russell's gradient, eq. 12"},
    {Scheme::ordoubadi, "ordoubadi", "tensio::normals::ordoubadi",
     "the colour gradient with Ordoubadi's image particles of colour 0"},
    {Scheme::cover_vector, "cover_vector", "tensio::normals::cover_vector",
     "minus the cover vector, on the surface particles; needs the cover-vector detection"}};

// the kernels take their labels by the enum's value
constexpr bool schemes_in_enum_order() {
  for (int i = 0; i < static_cast<int>(sizeof(schemes) / sizeof(schemes[0])); ++i)
    if (static_cast<int>(schemes[i].scheme) != i)
      return false;
  return true;
}
static_assert(schemes_in_enum_order(), "normals::schemes lists the schemes in enum order");

} // namespace tensio::normals
