// static_disk: every interface model on a disk or sphere at rest (the paper's figures 3 to 5):
// surface counts per detection method, normal angles against r_hat on the surface particles,
// curvature errors with prescribed normals (against the exact local (d-1)/r on r/R > 0.95, and
// in the bulk 0.2 < r/R < 0.6) and kappa R / (d-1) with computed corrected normals.
#include "references/static_disk.hpp"

#include "kernels/constants.hpp"
#include "kernels/curvature_table.hpp"
#include "kernels/detection_table.hpp"
#include "kernels/normals_table.hpp"

#include <algorithm>
#include <cmath>

namespace tensio {
namespace {

// Per particle: distance to the centre and the unit radial direction.
struct Radial {
  std::vector<double> r;
  std::vector<double> dir; // count * dimension
};

Radial radial(const HostField& x, const Scene& s) {
  Radial out;
  const int d = x.components;
  for (int i = 0; i < x.count(); ++i) {
    double r2 = 0.0;
    for (int c = 0; c < d; ++c) {
      const double u = x.real[static_cast<std::size_t>(i) * d + c] - s.center[c];
      r2 += u * u;
    }
    const double r = std::sqrt(r2);
    out.r.push_back(r);
    for (int c = 0; c < d; ++c)
      out.dir.push_back((x.real[static_cast<std::size_t>(i) * d + c] - s.center[c]) / r);
  }
  return out;
}

struct Stats {
  double sum = 0.0, max = 0.0;
  long count = 0;
  void add(double v) {
    sum += v;
    max = std::max(max, v);
    ++count;
  }
  double mean() const { return count ? sum / count : 0.0; }
};

} // namespace

nlohmann::json StaticDisk::summary(const std::vector<Observation>&, const HostFields* all) const {
  const HostFields& fields = *all;
  const int d = scene_.dimension;
  const Radial rad = radial(*find_field(fields, "x"), scene_);
  const int n = static_cast<int>(rad.r.size());
  const double R = scene_.radius;
  nlohmann::json detection, normal_metrics, prescribed, computed;
  for (const auto& variant : detection::analysed) {
    const char* method = variant.name;
    const auto& flags = find_field(fields, std::string("surface_") + method)->integer;
    detection[method]["surface_count"] = std::count(flags.begin(), flags.end(), 1);
  }
  const auto& surface = find_field(fields, "surface_kernel_summation")->integer;
  for (const auto& entry : normals::schemes) {
    const char* scheme = entry.name;
    const auto& nhat = find_field(fields, std::string("nhat_") + scheme)->real;
    const auto& on = std::string(scheme) == "cover_vector"
                         ? find_field(fields, "surface_cover_vector")->integer
                         : surface;
    Stats angle;
    long missing = 0;
    for (int i = 0; i < n; ++i) {
      if (on[i] == 0)
        continue;
      double length = 0.0, cosine = 0.0;
      for (int c = 0; c < d; ++c) {
        const double v = nhat[static_cast<std::size_t>(i) * d + c];
        length += v * v;
        cosine += v * rad.dir[static_cast<std::size_t>(i) * d + c];
      }
      if (length == 0.0) {
        ++missing;
        continue;
      }
      angle.add(std::acos(std::clamp(cosine / std::sqrt(length), -1.0, 1.0)) * 180.0 / pi);
    }
    normal_metrics[scheme] = {{"angle_mean_deg", angle.mean()},
                              {"angle_max_deg", angle.max},
                              {"evaluated", angle.count},
                              {"without_normal", missing}};
  }
  const auto& band = find_field(fields, "band")->integer;
  for (const auto& [id, formula] : curvature::formulas) {
    const auto& k = find_field(fields, std::string("curvature_prescribed_") + formula)->real;
    Stats near, bulk;
    for (int i = 0; i < n; ++i) {
      const double exact = (d - 1) / rad.r[i];
      const double error = std::fabs(k[i] - exact) / exact;
      if (rad.r[i] > 0.95 * R)
        near.add(error);
      else if (rad.r[i] > 0.2 * R && rad.r[i] < 0.6 * R)
        bulk.add(error);
    }
    prescribed[formula] = {{"rel_err_mean", near.mean()},
                           {"rel_err_max", near.max},
                           {"particles", near.count},
                           {"bulk_rel_err_mean", bulk.mean()},
                           {"bulk_rel_err_max", bulk.max}};
    const auto& kc = find_field(fields, std::string("curvature_") + formula)->real;
    Stats kR;
    double square = 0.0;
    for (int i = 0; i < n; ++i)
      if (surface[i] != 0 && band[i] != 0) {
        kR.add(kc[i] * R / (d - 1));
        square += (kc[i] * R / (d - 1)) * (kc[i] * R / (d - 1));
      }
    const double mean = kR.mean();
    computed[formula] = {
        {"kR_mean", mean},
        {"kR_std", kR.count ? std::sqrt(std::max(0.0, square / kR.count - mean * mean)) : 0.0},
        {"particles", kR.count}};
  }
  return {{"detection", detection},
          {"normals", normal_metrics},
          {"curvature_prescribed", prescribed},
          {"curvature_computed", computed}};
}

} // namespace tensio
