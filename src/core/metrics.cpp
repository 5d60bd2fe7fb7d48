#include "core/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tensio {
namespace {

const char* axis[3] = {"x", "y", "z"};

std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

} // namespace

std::vector<std::string> Metrics::case_columns() const {
  if (scene_.reference == "free_fall")
    return {"center_of_mass_error"};
  return {};
}

// free_fall: |x_com(t) - (x_com(0) + v0 t + g t^2 / 2)|, the deviation from the exact
// trajectory of a body whose internal forces sum to zero.
std::vector<double> Metrics::case_values(const Observation& o) const {
  if (scene_.reference != "free_fall" || series_.empty())
    return std::vector<double>(case_columns().size(), 0.0);
  const Observation& first = series_.front();
  const double t = o.time - first.time;
  double error2 = 0.0;
  for (int d = 0; d < scene_.dimension; ++d) {
    const double v0 = scene_.velocity == "uniform" ? scene_.velocity_value[d] : 0.0;
    const double exact = first.center_of_mass[d] + v0 * t + 0.5 * scene_.gravity[d] * t * t;
    error2 += (o.center_of_mass[d] - exact) * (o.center_of_mass[d] - exact);
  }
  return {std::sqrt(error2)};
}

std::string Metrics::csv_header() const {
  std::string h = "step,t,dt,dt_limit,kinetic_energy,max_speed";
  for (int d = 0; d < scene_.dimension; ++d)
    h += std::string(",com_") + axis[d];
  for (int d = 0; d < scene_.dimension; ++d)
    h += std::string(",lower_") + axis[d] + ",upper_" + axis[d];
  for (const auto& c : case_columns())
    h += "," + c;
  return h;
}

std::string Metrics::csv_row(const Observation& o) const {
  std::string r = std::to_string(o.step) + "," + number(o.time) + "," + number(o.dt) + "," +
                  o.dt_limit + "," + number(o.kinetic_energy) + "," + number(o.max_speed);
  for (int d = 0; d < scene_.dimension; ++d)
    r += "," + number(o.center_of_mass[d]);
  for (int d = 0; d < scene_.dimension; ++d)
    r += "," + number(o.lower[d]) + "," + number(o.upper[d]);
  for (double v : case_values(o))
    r += "," + number(v);
  return r;
}

void Metrics::observe(const Observation& o) {
  series_.push_back(o);
}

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

void Metrics::analyse_static_disk(const HostFields& fields) {
  const int d = scene_.dimension;
  const Radial rad = radial(*find_field(fields, "x"), scene_);
  const int n = static_cast<int>(rad.r.size());
  const double R = scene_.radius;
  nlohmann::json detection, normal_metrics, prescribed, computed;
  for (const char* method : {"kernel_summation", "cover_vector", "disk_sectors",
                             "combined_cover_vector", "combined_disk_sectors"}) {
    const auto& flags = find_field(fields, std::string("surface_") + method)->integer;
    detection[method]["surface_count"] = std::count(flags.begin(), flags.end(), 1);
  }
  const auto& surface = find_field(fields, "surface_kernel_summation")->integer;
  for (const char* scheme :
       {"color_gradient", "color_gradient_corrected", "russell", "ordoubadi", "cover_vector"}) {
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
      angle.add(std::acos(std::clamp(cosine / std::sqrt(length), -1.0, 1.0)) * 180.0 / M_PI);
    }
    normal_metrics[scheme] = {{"angle_mean_deg", angle.mean()},
                              {"angle_max_deg", angle.max},
                              {"evaluated", angle.count},
                              {"without_normal", missing}};
  }
  const auto& band = find_field(fields, "band")->integer;
  for (const char* formula : {"morris", "sirotkin", "adami"}) {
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
  static_disk_ = {{"detection", detection},
                  {"normals", normal_metrics},
                  {"curvature_prescribed", prescribed},
                  {"curvature_computed", computed}};
}

nlohmann::json Metrics::summary() const {
  nlohmann::json m = recorded_;
  m.update(static_disk_);
  if (series_.empty())
    return m;
  const Observation& last = series_.back();
  double max_speed = 0.0;
  for (const auto& o : series_)
    max_speed = std::max(max_speed, o.max_speed);
  m["max_velocity"] = max_speed;
  m["kinetic_energy_end"] = last.kinetic_energy;
  if (scene_.reference == "free_fall") {
    double worst = 0.0;
    for (const auto& o : series_)
      worst = std::max(worst, case_values(o)[0]);
    const double t = last.time - series_.front().time;
    double g = 0.0;
    for (double c : scene_.gravity)
      g += c * c;
    const double fall = 0.5 * std::sqrt(g) * t * t;
    m["center_of_mass_error"] = worst;
    m["fall_distance"] = fall;
    m["center_of_mass_relative_error"] = fall > 0.0 ? worst / fall : 0.0;
  }
  return m;
}

} // namespace tensio
