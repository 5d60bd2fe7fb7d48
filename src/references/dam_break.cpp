#include "references/dam_break.hpp"

#include "kernels/constants.hpp"
#include "kernels/detection_table.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace tensio {
namespace {

// A host-side cell list of points, for the depth test.
class PointCells {
public:
  PointCells(const std::vector<const HostField*>& sets, double cell, int dimension)
      : cell_(cell), dimension_(dimension) {
    for (const HostField* set : sets)
      for (int i = 0; set && i < set->count(); ++i) {
        std::array<double, 3> p{};
        for (int d = 0; d < dimension; ++d)
          p[d] = set->real[static_cast<std::size_t>(i) * set->components + d];
        cells_[key(p)].push_back(p);
      }
  }
  // The points within radius of p, counted up to `enough`.
  long count_within(const std::array<double, 3>& p, double radius, long enough) const {
    long found = 0;
    const long c[3] = {index(p[0]), index(p[1]), dimension_ == 3 ? index(p[2]) : 0};
    const int reach = static_cast<int>(std::ceil(radius / cell_));
    for (long a = -reach; a <= reach; ++a)
      for (long b = -reach; b <= reach; ++b)
        for (long e = (dimension_ == 3 ? -reach : 0); e <= (dimension_ == 3 ? reach : 0); ++e) {
          const auto it = cells_.find(combine(c[0] + a, c[1] + b, c[2] + e));
          if (it == cells_.end())
            continue;
          for (const auto& q : it->second) {
            double r2 = 0.0;
            for (int d = 0; d < dimension_; ++d)
              r2 += (p[d] - q[d]) * (p[d] - q[d]);
            if (r2 < radius * radius && ++found >= enough)
              return found;
          }
        }
    return found;
  }

private:
  long index(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  static long long combine(long a, long b, long c) {
    return (static_cast<long long>(a) * 73856093) ^ (static_cast<long long>(b) * 19349663) ^
           (static_cast<long long>(c) * 83492791);
  }
  long long key(const std::array<double, 3>& p) const {
    return combine(index(p[0]), index(p[1]), dimension_ == 3 ? index(p[2]) : 0);
  }
  double cell_;
  int dimension_;
  std::unordered_map<long long, std::vector<std::array<double, 3>>> cells_;
};

} // namespace

std::vector<bool> deep_particles(const HostField& x, const HostField* walls, double r_c,
                                 double dx) {
  const int dim = x.components;
  const PointCells occupied({&x, walls}, r_c, dim);
  // empty sample points on a lattice of spacing dx/2 (dx in 3D) around the liquid
  const double spacing = dim == 2 ? 0.5 * dx : dx;
  std::array<double, 3> lo{}, hi{};
  for (int d = 0; d < dim; ++d) {
    lo[d] = 1e300;
    hi[d] = -1e300;
  }
  for (int i = 0; i < x.count(); ++i)
    for (int d = 0; d < dim; ++d) {
      const double v = x.real[static_cast<std::size_t>(i) * dim + d];
      lo[d] = std::min(lo[d], v - 3.0 * r_c);
      hi[d] = std::max(hi[d], v + 3.0 * r_c);
    }
  long counts[3] = {1, 1, 1};
  for (int d = 0; d < dim; ++d)
    counts[d] = static_cast<long>(std::ceil((hi[d] - lo[d]) / spacing));
  const double ratio = r_c / dx;
  const long half_full = static_cast<long>(
      std::ceil(0.5 * (dim == 2 ? pi * ratio * ratio : 4.0 / 3.0 * pi * ratio * ratio * ratio)));
  HostField empty{"empty", dim, false, {}, {}};
  for (long k = 0; k < counts[2]; ++k)
    for (long j = 0; j < counts[1]; ++j)
      for (long i = 0; i < counts[0]; ++i) {
        const std::array<double, 3> p{lo[0] + (i + 0.5) * spacing, lo[1] + (j + 0.5) * spacing,
                                      dim == 3 ? lo[2] + (k + 0.5) * spacing : 0.0};
        if (occupied.count_within(p, r_c, half_full) < half_full)
          for (int d = 0; d < dim; ++d)
            empty.real.push_back(p[d]);
      }
  const PointCells empties({&empty}, 2.0 * r_c, dim);
  std::vector<bool> deep(x.count());
  for (int i = 0; i < x.count(); ++i) {
    std::array<double, 3> p{};
    for (int d = 0; d < dim; ++d)
      p[d] = x.real[static_cast<std::size_t>(i) * dim + d];
    deep[i] = empties.count_within(p, 2.0 * r_c, 1) == 0;
  }
  return deep;
}

void DamBreak::annotate_snapshot(HostFields& fields) const {
  const auto deep = deep_particles(*find_field(fields, "x"), find_field(fields, "wall_x"),
                                   scene_.support_radius, scene_.dx);
  HostField f{"deep", 1, true, {}, std::vector<int>(deep.begin(), deep.end())};
  fields.push_back(std::move(f));
}

nlohmann::json DamBreak::summary(const std::vector<Observation>&, const HostFields* fields) const {
  const HostField& x = *find_field(*fields, "x");
  const auto deep =
      deep_particles(x, find_field(*fields, "wall_x"), scene_.support_radius, scene_.dx);
  const long deep_count = std::count(deep.begin(), deep.end(), true);
  nlohmann::json detection;
  for (const auto& variant : detection::analysed) {
    const char* method = variant.name;
    const auto& flags = find_field(*fields, std::string("surface_") + method)->integer;
    long false_positives = 0;
    for (std::size_t i = 0; i < flags.size(); ++i)
      false_positives += flags[i] && deep[i];
    detection[method] = {{"surface_count", std::count(flags.begin(), flags.end(), 1)},
                         {"interior_false_positives", false_positives}};
  }
  return {{"detection", detection}, {"deep_particles", deep_count}};
}

} // namespace tensio
