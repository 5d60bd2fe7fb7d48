#pragma once
// The surface-particle detections a scene may name (surface_tension.detection), with the
// description the schema gives each, and the variants the static-disk and dam-break analyses
// compare: the one list read by the schema, the stages' dispatch (src/core/interface_stages.hpp),
// the plan's analysis fields, the references and `tensio bench` (kernels/detection.hpp implements
// them). Plain constants, no Kokkos: the scene library includes it too.
#include "kernels/choice_table.hpp"

namespace tensio {

enum class DetectionMethod { kernel_summation, cover_vector, disk_sectors, combined, none };

namespace detection {

inline constexpr Choice<DetectionMethod> methods[] = {
    {DetectionMethod::kernel_summation, "kernel_summation",
     "surface where the colour c_i is below detection.threshold"},
    {DetectionMethod::cover_vector, "cover_vector",
     "surface where no neighbour lies in the cone about the cover vector, eq. 6"},
    {DetectionMethod::disk_sectors, "disk_sectors",
     "surface where a sector of the disk about the particle is empty"},
    {DetectionMethod::combined, "combined",
     "kernel summation picks candidates for detection.combined_with"},
    {DetectionMethod::none, "none", "no surface particles (the band is the normal filter)"}};

// The detections the analyses compare, each with its own surface field `surface_<name>`.
struct Variant {
  const char* name;
  DetectionMethod method;
  DetectionMethod combined_with;
};

inline constexpr Variant analysed[] = {
    {"kernel_summation", DetectionMethod::kernel_summation, DetectionMethod::none},
    {"cover_vector", DetectionMethod::cover_vector, DetectionMethod::none},
    {"disk_sectors", DetectionMethod::disk_sectors, DetectionMethod::none},
    {"combined_cover_vector", DetectionMethod::combined, DetectionMethod::cover_vector},
    {"combined_disk_sectors", DetectionMethod::combined, DetectionMethod::disk_sectors}};

} // namespace detection
} // namespace tensio
