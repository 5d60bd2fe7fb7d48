#pragma once
// The particles of a run on several ranks (issue 19): each rank owns the particles of its slab
// of cell columns (slabs.hpp) and holds, after them, ghost copies of the particles of the other
// ranks' columns beside its slab. The neighbour lists take a rank's owned particles as queries
// and owned and ghost particles as neighbours, each row in the order of the ids, so that every
// owned particle sums over the same neighbours, in the same order, as on one rank.
// - rebuild(), at every build of the lists (where the binned positions were just taken): drops
//   the ghosts, rebalances the slabs by particle count where they drifted past the threshold
//   (slabs.hpp), migrates the particles that left a slab to their new owner, and sends every rank
//   the ghosts it needs, with all their state. The particles are chosen and moved on the device
//   (state_rows.hpp); the host sees the counts per column and the packed rows of the particles
//   that migrate or become ghosts. With a Verlet skin the lists are rebuilt once a particle has
//   moved skin / 2, so between two builds no particle comes within r_c of one that its rank holds
//   neither as owned nor as ghost.
// - follow(), after the binning has sorted owned and ghost particles: where each now lies.
// - refresh(), before a stage that reads neighbours: the owners' current values of the fields
//   it reads, copied into the ghosts (packed on the device, and exchanged from the device's
//   buffers where the MPI takes device pointers, else through host mirrors).
#include "core/particles.hpp"
#include "kernels/cell_grid.hpp"
#include "kernels/compat.hpp"
#include "parallel/ranks.hpp"
#include "parallel/slabs.hpp"
#include "parallel/state_rows.hpp"

#include <Kokkos_Timer.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace tensio::parallel {

namespace detail {

// Component c of particle i of a scalar, vector or matrix field.
template <class View>
KOKKOS_INLINE_FUNCTION typename View::reference_type entry(const View& f, int i, int c) {
  if constexpr (View::rank == 1)
    return f(i);
  else if constexpr (View::rank == 2)
    return f(i, c);
  else
    return f(i, c / static_cast<int>(f.extent(2)), c % static_cast<int>(f.extent(2)));
}

template <class View>
int components(const View& f) {
  if constexpr (View::rank == 1)
    return 1;
  else if constexpr (View::rank == 2)
    return static_cast<int>(f.extent(1));
  else
    return static_cast<int>(f.extent(1) * f.extent(2));
}

using Buffer = Kokkos::View<double*, MemSpace>;

// buffer(k * stride + offset + c) = field(index(k), c): the owners' values for the ghosts.
template <class View>
void pack(const View& field, const IndexField& index, const Buffer& buffer, int stride, int offset,
          int count) {
  const int width = components(field);
  Kokkos::parallel_for(
      "tensio::halo::pack", each_particle(count), KOKKOS_LAMBDA(const int k) {
        const int i = index(k);
        for (int c = 0; c < width; ++c)
          buffer(k * stride + offset + c) = static_cast<double>(entry(field, i, c));
      });
}

// field(index(k), c) = buffer(k * stride + offset + c): the ghosts' values from their owners.
template <class View>
void unpack(const View& field, const IndexField& index, const Buffer& buffer, int stride,
            int offset, int count) {
  using Value = typename View::non_const_value_type;
  const int width = components(field);
  Kokkos::parallel_for(
      "tensio::halo::unpack", each_particle(count), KOKKOS_LAMBDA(const int k) {
        const int i = index(k);
        for (int c = 0; c < width; ++c)
          entry(field, i, c) = static_cast<Value>(buffer(k * stride + offset + c));
      });
}

} // namespace detail

template <int Dim>
class Halo {
public:
  // On several ranks, unless made local.
  bool active() const { return active_; }
  // This rank alone runs the simulation (a helper run every rank makes whole, such as the flat
  // surface of the delta's normalisation): no slabs, no ghosts, no collectives.
  void local() { active_ = false; }
  // Every rank holds every particle (a start, or a checkpoint read by all): the next rebuild
  // keeps each rank's own and sends nothing.
  void replicated() { replicated_ = true; }

  // depth_in_cells: how many cells' width of ghosts lie beside a slab; 2 where wall particles
  // (which every rank holds) read the liquid within r_c and are read by it: a wall particle read
  // by an owned particle then has its whole support among the owned and ghost particles.
  void rebuild(Particles<Dim>& p, const CellGrid<Dim>& grid, int depth_in_cells);
  // perm(k): the index before the binning of the particle now at k, for all p.n particles.
  void follow(const IndexField& perm, int n);
  // Copies the owners' values of the named fields (state or derived) into the ghosts, in one
  // exchange (none where the halo is not active).
  void refresh(Particles<Dim>& p, const std::vector<std::string>& names);
  // The same for a field that is not the particles' (a solver's work vector), of all the
  // particles this rank holds.
  void refresh(const ScalarField& field);

  // Collectives over the ranks of this run: the identity where the halo is not active (one rank,
  // or a helper run that this rank makes whole alone), so that a stage calls them unguarded.
  void max(std::vector<double>& values) const {
    if (active_)
      parallel::max(values);
  }
  double max(double value) const { return active_ ? parallel::max(value) : value; }
  double min(double value) const { return active_ ? parallel::min(value) : value; }
  void sum(std::vector<long>& values) const {
    if (active_)
      parallel::sum(values);
  }
  void sum(std::vector<double>& values) const {
    if (active_)
      parallel::sum(values);
  }
  long sum(long value) const { return active_ ? parallel::sum(value) : value; }
  double sum(double value) const { return active_ ? parallel::sum(value) : value; }
  int ghosts() const { return ghosts_; }
  // Particles this rank has sent to another owner, over the run.
  long migrated() const { return migrated_; }
  // The builds that moved the slabs' edges (the first included), over the run.
  long rebalances() const { return rebalances_; }
  // Seconds spent in rebuild (migration and ghosts) and in refresh, and their counts.
  double migration_seconds() const { return migration_seconds_; }
  double refresh_seconds() const { return refresh_seconds_; }
  // Whether refreshes hand the MPI the device's buffers (ranks.hpp: takes_device_pointers).
  bool device_buffers() const { return device_buffers_; }
  // Values this rank sent to refresh ghosts, and the refreshes (exchanges), over the run.
  double halo_values_sent() const { return values_sent_; }
  long refreshes() const { return refreshes_; }

private:
  template <class F>
  static void visit(Particles<Dim>& p, const std::string& name, F&& f);
  // One exchange of the fields that for_each(f) hands to f, in its order.
  template <class ForEach>
  void exchange_fields(ForEach&& for_each);

  Slabs slabs_;
  bool active_ = size() > 1;
  bool replicated_ = false;
  bool device_buffers_ = active_ && takes_device_pointers(compat::gpu_interface());
  int ghosts_ = 0;
  long migrated_ = 0;
  long rebalances_ = 0;
  long refreshes_ = 0;
  // the owned particles each rank receives as ghosts (indices here, by rank), and where each
  // ghost from each rank lies (in the order they came)
  std::vector<int> send_counts_, recv_counts_;
  // the particles this rank sends as ghosts, by rank: before the binning's sort and after it
  IndexField send_before_, send_index_;
  IndexField ghost_index_; // where each ghost lies, in the order they came
  // the refreshes' buffers and their host mirrors (the same memory on a host backend), grown
  // when a refresh needs more
  detail::Buffer send_buffer_, recv_buffer_;
  detail::Buffer::HostMirror host_send_, host_recv_;
  double migration_seconds_ = 0.0, refresh_seconds_ = 0.0, values_sent_ = 0.0;
};

template <int Dim>
template <class F>
void Halo<Dim>::visit(Particles<Dim>& p, const std::string& name, F&& f) {
  if (name == "x")
    return f(p.x);
  if (name == "v")
    return f(p.v);
  if (name == "rho")
    return f(p.rho);
  if (name == "m")
    return f(p.m);
  if (name == "a")
    return f(p.a);
  if (name == "id")
    return f(p.id);
  if (const auto s = p.scalars.find(name); s != p.scalars.end())
    return f(s->second);
  if (const auto v = p.vectors.find(name); v != p.vectors.end())
    return f(v->second);
  if (const auto m = p.matrices.find(name); m != p.matrices.end())
    return f(m->second);
  if (const auto i = p.indices.find(name); i != p.indices.end())
    return f(i->second);
  throw std::logic_error("halo: no field '" + name + "' to refresh");
}

template <int Dim>
void Halo<Dim>::rebuild(Particles<Dim>& p, const CellGrid<Dim>& grid, int depth_in_cells) {
  // a neighbour lies less than a cell (r_c + skin) away, in x, hence at most this many columns
  const int depth = depth_in_cells * rows::columns_per_cell;
  Kokkos::Timer timer;
  const bool binned = p.keeps_binned;
  const int w = rows::width<Dim>(binned);
  const int me = rank(), ranks = size();
  const int owned = p.owned;
  const binning::StateViews<Dim> state = p.state_views();

  // the slabs, from the particles per column of every rank (all of them already here when
  // replicated)
  const IndexField column = rows::columns(grid, p.binned(), owned);
  std::vector<long> per_column =
      rows::per_column(column, owned, grid.cells[0] * rows::columns_per_cell);
  if (!replicated_)
    sum(per_column);
  bool moved = false;
  slabs_ = rebalance(slabs_, per_column, ranks, moved);
  rebalances_ += moved ? 1 : 0;

  // migration: the particles that left this rank's slab go to their owner, grouped by rank in
  // index order (replicated: every rank keeps its own and drops the rest, which their owners
  // hold)
  const IndexField owner = rows::owners(column, slabs_.first, owned);
  const IndexField kept = rows::select("tensio::halo::kept", owned, rows::OwnedBy{owner, me, true});
  std::vector<double> leaving;
  std::vector<int> counts(ranks, 0), came;
  if (!replicated_) {
    const IndexField moving =
        rows::select("tensio::halo::leaving", owned, rows::OwnedBy{owner, me, false});
    const std::vector<double> moved = rows::to_host(rows::pack(state, binned, moving));
    const int binned_at = binned ? 3 + 3 * Dim : 3; // the packed binned x
    for (int r = 0; r < ranks; ++r)
      for (std::size_t k = 0; k < moved.size(); k += w)
        if (slabs_.owner(rows::column_of(grid, moved[k + binned_at])) == r) {
          leaving.insert(leaving.end(), moved.begin() + k, moved.begin() + k + w);
          counts[r] += w;
        }
    migrated_ += static_cast<long>(moving.extent(0));
  }
  const std::vector<double> arrived = exchange(leaving, counts, came);
  replicated_ = false;
  const int kept_count = static_cast<int>(kept.extent(0));
  const int now_owned = kept_count + static_cast<int>(arrived.size()) / w;
  // the owned particles from now on: those kept, then those that arrived
  const auto fill_owned = [&](const binning::StateViews<Dim>& to) {
    binning::permute_state(state, to, kept, kept_count);
    rows::unpack(arrived, to, binned, kept_count);
  };
  Particles<Dim> mine;
  mine.keeps_binned = binned;
  mine.allocate_state(now_owned);
  const binning::StateViews<Dim> mine_state = mine.state_views();
  fill_owned(mine_state);

  // ghosts: this rank's particles in the `depth` columns beside another rank's slab, chosen on
  // the host among those near this slab's edges
  const IndexField mine_column = rows::columns(grid, mine.binned(), now_owned);
  const IndexField near =
      rows::select("tensio::halo::near_edges", now_owned,
                   rows::NearEdges{mine_column, slabs_.begin(me), slabs_.end(me), depth});
  IndexField near_column = allocate<IndexField>("tensio::halo::near_column", near.extent(0));
  Kokkos::parallel_for(
      "tensio::halo::near_column", each_particle(static_cast<int>(near.extent(0))),
      KOKKOS_LAMBDA(const int k) { near_column(k) = mine_column(near(k)); });
  const auto near_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), near);
  const auto near_column_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), near_column);
  send_counts_.assign(ranks, 0);
  std::vector<int> send;
  for (int r = 0; r < ranks; ++r) {
    if (r == me || slabs_.empty(r))
      continue;
    for (std::size_t k = 0; k < near_h.extent(0); ++k) {
      const int c = near_column_h(k);
      if (c >= slabs_.begin(r) - depth && c < slabs_.end(r) + depth) {
        send.push_back(near_h(k));
        ++send_counts_[r];
      }
    }
  }
  send_before_ = allocate<IndexField>("tensio::halo::send_before", send.size());
  Kokkos::deep_copy(
      send_before_,
      Kokkos::View<const int*, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>>(
          send.data(), send.size()));
  std::vector<int> value_counts(ranks);
  for (int r = 0; r < ranks; ++r)
    value_counts[r] = send_counts_[r] * w;
  const std::vector<double> ghost_rows = exchange(
      rows::to_host(rows::pack(mine_state, binned, send_before_)), value_counts, recv_counts_);
  for (auto& c : recv_counts_)
    c /= w;
  ghosts_ = static_cast<int>(ghost_rows.size()) / w;

  // the new state: owned, then ghosts; the derived fields follow the new count
  p.allocate_state(now_owned + ghosts_);
  p.owned = now_owned;
  fill_owned(p.state_views());
  rows::unpack(ghost_rows, p.state_views(), binned, now_owned);
  p.allocate_derived(p.derived);
  migration_seconds_ += timer.seconds();
}

template <int Dim>
void Halo<Dim>::follow(const IndexField& perm, int n) {
  const IndexField now = allocate<IndexField>("tensio::halo::now", n);
  Kokkos::parallel_for(
      "tensio::halo::invert_permutation", each_particle(n),
      KOKKOS_LAMBDA(const int k) { now(perm(k)) = k; });
  const int owned = n - ghosts_, sending = static_cast<int>(send_before_.extent(0));
  const IndexField before = send_before_;
  send_index_ = allocate<IndexField>("tensio::halo::send_index", sending);
  ghost_index_ = allocate<IndexField>("tensio::halo::ghost_index", ghosts_);
  const IndexField send = send_index_, ghost = ghost_index_;
  Kokkos::parallel_for(
      "tensio::halo::send_index", each_particle(sending),
      KOKKOS_LAMBDA(const int k) { send(k) = now(before(k)); });
  Kokkos::parallel_for(
      "tensio::halo::ghost_index", each_particle(ghosts_),
      KOKKOS_LAMBDA(const int g) { ghost(g) = now(owned + g); });
}

template <int Dim>
void Halo<Dim>::refresh(Particles<Dim>& p, const std::vector<std::string>& names) {
  if (!active_ || names.empty())
    return;
  exchange_fields([&](auto&& f) {
    for (const auto& name : names)
      visit(p, name, f);
  });
}

template <int Dim>
void Halo<Dim>::refresh(const ScalarField& field) {
  if (!active_)
    return;
  exchange_fields([&](auto&& f) { f(field); });
}

template <int Dim>
template <class ForEach>
void Halo<Dim>::exchange_fields(ForEach&& for_each) {
  Kokkos::Timer timer;
  int stride = 0;
  for_each([&](const auto& f) { stride += detail::components(f); });
  // every rank refreshes the same fields at the same stage: the exchange is collective
  const int sending = static_cast<int>(send_index_.extent(0));
  const std::size_t out = static_cast<std::size_t>(sending) * stride,
                    in = static_cast<std::size_t>(ghosts_) * stride;
  if (send_buffer_.extent(0) < out) {
    send_buffer_ = detail::Buffer("tensio::halo::send", out);
    if (!device_buffers_)
      host_send_ = Kokkos::create_mirror_view(send_buffer_);
  }
  if (recv_buffer_.extent(0) < in) {
    recv_buffer_ = detail::Buffer("tensio::halo::recv", in);
    if (!device_buffers_)
      host_recv_ = Kokkos::create_mirror_view(recv_buffer_);
  }
  int offset = 0;
  for_each([&](const auto& f) {
    detail::pack(f, send_index_, send_buffer_, stride, offset, sending);
    offset += detail::components(f);
  });
  std::vector<int> out_counts(send_counts_), in_counts(recv_counts_);
  for (auto& c : out_counts)
    c *= stride;
  for (auto& c : in_counts)
    c *= stride;
  if (device_buffers_) {
    Kokkos::fence(); // packed before the MPI reads the buffer
    exchange(send_buffer_.data(), out_counts, recv_buffer_.data(), in_counts);
  } else {
    const auto used = [](std::size_t count) { return std::make_pair(std::size_t{0}, count); };
    Kokkos::deep_copy(Kokkos::subview(host_send_, used(out)),
                      Kokkos::subview(send_buffer_, used(out)));
    exchange(host_send_.data(), out_counts, host_recv_.data(), in_counts);
    Kokkos::deep_copy(Kokkos::subview(recv_buffer_, used(in)),
                      Kokkos::subview(host_recv_, used(in)));
  }
  offset = 0;
  for_each([&](const auto& f) {
    detail::unpack(f, ghost_index_, recv_buffer_, stride, offset, ghosts_);
    offset += detail::components(f);
  });
  values_sent_ += static_cast<double>(out);
  ++refreshes_;
  refresh_seconds_ += timer.seconds();
}

} // namespace tensio::parallel
