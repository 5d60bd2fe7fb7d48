#pragma once
// The particles of a run on several ranks (issue 19): each rank owns the particles of its slab
// of cell columns (slabs.hpp) and holds, after them, ghost copies of the particles of the other
// ranks' columns beside its slab. The neighbour lists take a rank's owned particles as queries
// and owned and ghost particles as neighbours, each row in the order of the ids, so that every
// owned particle sums over the same neighbours, in the same order, as on one rank.
// - rebuild(), at every build of the lists (where the binned positions were just taken): drops
//   the ghosts, balances the slabs by particle count, migrates the particles that left a slab to
//   their new owner, and sends every rank the ghosts it needs, with all their state. With a
//   Verlet skin the lists are rebuilt once a particle has moved skin / 2, so between two builds
//   no particle comes within r_c of one that its rank holds neither as owned nor as ghost.
// - follow(), after the binning has sorted owned and ghost particles: where each now lies.
// - refresh(), before a stage that reads neighbours: the owners' current values of the fields
//   it reads, copied into the ghosts (packed on the device, exchanged through host buffers).
#include "core/particles.hpp"
#include "kernels/cell_grid.hpp"
#include "parallel/ranks.hpp"
#include "parallel/slabs.hpp"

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
  bool active() const { return size() > 1; }
  // Every rank holds every particle (a start, or a checkpoint read by all): the next rebuild
  // keeps each rank's own and sends nothing.
  void replicated() { replicated_ = true; }

  // depth: the columns of ghosts beside a slab; 2 where wall particles (which every rank holds)
  // read the liquid within r_c and are read by it: a wall particle read by an owned particle
  // then has its whole support among the owned and ghost particles.
  void rebuild(Particles<Dim>& p, const CellGrid<Dim>& grid, int depth);
  // perm(k): the index before the binning of the particle now at k, for all p.n particles.
  void follow(const IndexField& perm, int n);
  // Copies the owners' values of the named fields (state or derived) into the ghosts, in one
  // exchange.
  void refresh(Particles<Dim>& p, const std::vector<std::string>& names);

  const Slabs& slabs() const { return slabs_; }
  int ghosts() const { return ghosts_; }
  // Particles this rank has sent to another owner, over the run.
  long migrated() const { return migrated_; }
  // Seconds spent in rebuild (migration and ghosts) and in refresh, and their counts.
  double migration_seconds() const { return migration_seconds_; }
  double refresh_seconds() const { return refresh_seconds_; }
  // Values this rank sent to refresh ghosts, and the refreshes (exchanges), over the run.
  double halo_values_sent() const { return values_sent_; }
  long refreshes() const { return refreshes_; }

private:
  // the state of a particle, packed: id, rho, m, x, v, a and (with a skin) the binned x
  static int width(bool binned) { return 3 + 3 * Dim + (binned ? Dim : 0); }

  template <class F>
  static void visit(Particles<Dim>& p, const std::string& name, F&& f);

  Slabs slabs_;
  bool replicated_ = false;
  int ghosts_ = 0;
  long migrated_ = 0;
  long refreshes_ = 0;
  // the owned particles each rank receives as ghosts (indices here, by rank), and where each
  // ghost from each rank lies (in the order they came)
  std::vector<int> send_counts_, recv_counts_;
  std::vector<int> send_host_, ghost_host_;
  IndexField send_index_, ghost_index_;
  detail::Buffer send_buffer_, recv_buffer_;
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
void Halo<Dim>::rebuild(Particles<Dim>& p, const CellGrid<Dim>& grid, int depth) {
  Kokkos::Timer timer;
  const bool binned = p.keeps_binned;
  const int w = width(binned);
  const int me = rank(), ranks = size();
  const int owned = p.owned;
  const auto h = [&](const auto& view) {
    return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view);
  };
  const auto id = h(p.id);
  const auto rho = h(p.rho), m = h(p.m);
  const auto x = h(p.x), v = h(p.v), a = h(p.a);
  const auto xb = binned ? h(p.x_binned) : x;
  const auto pack_particle = [&](int i, std::vector<double>& out) {
    out.push_back(id(i));
    out.push_back(rho(i));
    out.push_back(m(i));
    for (const auto* f : {&x, &v, &a})
      for (int d = 0; d < Dim; ++d)
        out.push_back((*f)(i, d));
    if (binned)
      for (int d = 0; d < Dim; ++d)
        out.push_back(xb(i, d));
  };
  // the column of a packed particle, from its binned position
  const int binned_at = binned ? 3 + 3 * Dim : 3;
  const auto column = [&](const double* row) { return grid.coordinate(row[binned_at], 0); };

  // the slabs, from the particles per column of every rank (all of them already here when
  // replicated)
  std::vector<long> per_column(static_cast<std::size_t>(grid.cells[0]), 0);
  for (int i = 0; i < owned; ++i)
    ++per_column[grid.coordinate(xb(i, 0), 0)];
  if (!replicated_)
    sum(per_column);
  slabs_ = balance_slabs(per_column, ranks);

  // migration: the particles that left this rank's slab go to their owner (replicated: every
  // rank keeps its own and drops the rest, which their owners hold)
  std::vector<double> mine, leaving;
  std::vector<std::vector<double>> to(ranks);
  for (int i = 0; i < owned; ++i) {
    const int o = slabs_.owner(grid.coordinate(xb(i, 0), 0));
    if (o == me)
      pack_particle(i, mine);
    else if (!replicated_)
      pack_particle(i, to[o]);
  }
  std::vector<int> counts(ranks), came;
  for (int r = 0; r < ranks; ++r) {
    counts[r] = static_cast<int>(to[r].size());
    leaving.insert(leaving.end(), to[r].begin(), to[r].end());
  }
  migrated_ += static_cast<long>(leaving.size()) / w;
  const auto arrived = exchange(leaving, counts, came);
  mine.insert(mine.end(), arrived.begin(), arrived.end());
  replicated_ = false;
  const int now_owned = static_cast<int>(mine.size()) / w;

  // ghosts: this rank's particles in the `depth` columns beside another rank's slab
  std::vector<double> outgoing;
  send_counts_.assign(ranks, 0);
  send_host_.clear();
  for (int r = 0; r < ranks; ++r) {
    if (r == me || slabs_.empty(r))
      continue;
    for (int k = 0; k < now_owned; ++k) {
      const int c = column(&mine[static_cast<std::size_t>(k) * w]);
      if (c >= slabs_.begin(r) - depth && c < slabs_.end(r) + depth) {
        send_host_.push_back(k);
        outgoing.insert(outgoing.end(), mine.begin() + static_cast<long>(k) * w,
                        mine.begin() + static_cast<long>(k + 1) * w);
        ++send_counts_[r];
      }
    }
  }
  std::vector<int> value_counts(ranks);
  for (int r = 0; r < ranks; ++r)
    value_counts[r] = send_counts_[r] * w;
  const auto ghost_rows = exchange(outgoing, value_counts, recv_counts_);
  for (auto& c : recv_counts_)
    c /= w;
  ghosts_ = static_cast<int>(ghost_rows.size()) / w;
  mine.insert(mine.end(), ghost_rows.begin(), ghost_rows.end());

  // the new state: owned, then ghosts; the derived fields follow the new count
  const int total = now_owned + ghosts_;
  p.allocate_state(total);
  p.owned = now_owned;
  auto hid = Kokkos::create_mirror_view(Kokkos::HostSpace(), p.id);
  auto hrho = Kokkos::create_mirror_view(Kokkos::HostSpace(), p.rho);
  auto hm = Kokkos::create_mirror_view(Kokkos::HostSpace(), p.m);
  auto hx = Kokkos::create_mirror_view(Kokkos::HostSpace(), p.x);
  auto hv = Kokkos::create_mirror_view(Kokkos::HostSpace(), p.v);
  auto ha = Kokkos::create_mirror_view(Kokkos::HostSpace(), p.a);
  auto hxb = binned ? Kokkos::create_mirror_view(Kokkos::HostSpace(), p.x_binned) : hx;
  for (int k = 0; k < total; ++k) {
    const double* row = &mine[static_cast<std::size_t>(k) * w];
    hid(k) = static_cast<int>(row[0]);
    hrho(k) = row[1];
    hm(k) = row[2];
    for (int d = 0; d < Dim; ++d) {
      hx(k, d) = row[3 + d];
      hv(k, d) = row[3 + Dim + d];
      ha(k, d) = row[3 + 2 * Dim + d];
      if (binned)
        hxb(k, d) = row[3 + 3 * Dim + d];
    }
  }
  Kokkos::deep_copy(p.id, hid);
  Kokkos::deep_copy(p.rho, hrho);
  Kokkos::deep_copy(p.m, hm);
  Kokkos::deep_copy(p.x, hx);
  Kokkos::deep_copy(p.v, hv);
  Kokkos::deep_copy(p.a, ha);
  if (binned)
    Kokkos::deep_copy(p.x_binned, hxb);
  p.allocate_derived(p.derived);
  migration_seconds_ += timer.seconds();
}

template <int Dim>
void Halo<Dim>::follow(const IndexField& perm, int n) {
  const auto before = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), perm);
  std::vector<int> now(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k)
    now[before(k)] = k;
  const int owned = n - ghosts_;
  auto send = Kokkos::View<int*, Kokkos::HostSpace>("send", send_host_.size());
  for (std::size_t k = 0; k < send_host_.size(); ++k)
    send(k) = now[send_host_[k]];
  auto ghost = Kokkos::View<int*, Kokkos::HostSpace>("ghost", static_cast<std::size_t>(ghosts_));
  for (int g = 0; g < ghosts_; ++g)
    ghost(g) = now[owned + g];
  send_index_ = IndexField("tensio::halo::send_index", send.extent(0));
  ghost_index_ = IndexField("tensio::halo::ghost_index", ghost.extent(0));
  Kokkos::deep_copy(send_index_, send);
  Kokkos::deep_copy(ghost_index_, ghost);
}

template <int Dim>
void Halo<Dim>::refresh(Particles<Dim>& p, const std::vector<std::string>& names) {
  if (names.empty())
    return;
  Kokkos::Timer timer;
  int stride = 0;
  for (const auto& name : names)
    visit(p, name, [&](const auto& f) { stride += detail::components(f); });
  // every rank refreshes the same fields at the same stage: the exchange is collective
  const int sending = static_cast<int>(send_index_.extent(0));
  const std::size_t out = static_cast<std::size_t>(sending) * stride,
                    in = static_cast<std::size_t>(ghosts_) * stride;
  if (send_buffer_.extent(0) < out)
    send_buffer_ = detail::Buffer("tensio::halo::send", out);
  if (recv_buffer_.extent(0) < in)
    recv_buffer_ = detail::Buffer("tensio::halo::recv", in);
  int offset = 0;
  for (const auto& name : names)
    visit(p, name, [&](const auto& f) {
      detail::pack(f, send_index_, send_buffer_, stride, offset, sending);
      offset += detail::components(f);
    });
  const auto host_send = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), send_buffer_);
  auto host_recv = Kokkos::create_mirror_view(Kokkos::HostSpace(), recv_buffer_);
  std::vector<int> out_counts(send_counts_), in_counts(recv_counts_);
  for (auto& c : out_counts)
    c *= stride;
  for (auto& c : in_counts)
    c *= stride;
  exchange(host_send.data(), out_counts, host_recv.data(), in_counts);
  Kokkos::deep_copy(recv_buffer_, host_recv);
  offset = 0;
  for (const auto& name : names)
    visit(p, name, [&](const auto& f) {
      detail::unpack(f, ghost_index_, recv_buffer_, stride, offset, ghosts_);
      offset += detail::components(f);
    });
  values_sent_ += static_cast<double>(out);
  ++refreshes_;
  refresh_seconds_ += timer.seconds();
}

} // namespace tensio::parallel
