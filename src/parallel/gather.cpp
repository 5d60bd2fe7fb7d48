#include "parallel/gather.hpp"

#include "parallel/ranks.hpp"

#include <stdexcept>

namespace tensio::parallel {

HostFields gather_by_id(const HostFields& mine) {
  const HostField* id = find_field(mine, "id");
  if (id == nullptr || !id->integral)
    throw std::logic_error("gather_by_id: the fields have no integer 'id'");
  // the ids of a run are 0 .. count - 1, each once: particle k of the gathered order goes to
  // place ids[k]
  const std::vector<int> ids = all_gather(id->integer);
  std::vector<std::size_t> order(ids.size(), ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const auto at = static_cast<std::size_t>(ids[k]);
    if (ids[k] < 0 || at >= ids.size() || order[at] != ids.size())
      throw std::logic_error("gather_by_id: the ranks' ids are not 0 .. count - 1, each once");
    order[at] = k;
  }
  HostFields all;
  for (const HostField& f : mine) {
    HostField g = f;
    const std::size_t c = static_cast<std::size_t>(f.components);
    const auto reorder = [&](const auto& gathered, auto& out) {
      out.resize(gathered.size());
      for (std::size_t k = 0; k < order.size(); ++k)
        for (std::size_t j = 0; j < c; ++j)
          out[k * c + j] = gathered[order[k] * c + j];
    };
    if (f.integral)
      reorder(all_gather(f.integer), g.integer);
    else
      reorder(all_gather(f.real), g.real);
    all.push_back(std::move(g));
  }
  return all;
}

} // namespace tensio::parallel
