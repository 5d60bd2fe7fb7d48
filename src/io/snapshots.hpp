#pragma once
// Snapshots for ParaView and Python: one HDF5 file per output time (particles_NNNNNN.h5, every
// allocated field, vectors with 3 components also in 2D) and particles.xdmf, a temporal
// collection that indexes them, rewritten whole after each snapshot so it is always complete.
#include "core/host_fields.hpp"

#include <string>
#include <vector>

namespace tensio {

struct SnapshotEntry {
  int index = 0;
  long step = 0;
  double time = 0.0;
};

class SnapshotWriter {
public:
  // writes = false: the index is kept and nothing is written (a rank other than the first of a
  // run on several, whose first rank writes the gathered fields)
  SnapshotWriter(std::string directory, int dimension, bool writes = true);
  // Continues an index after a restart: entries whose files exist in the directory are kept.
  void resume(const std::vector<SnapshotEntry>& earlier);
  void write(const HostFields& fields, long step, double time);
  const std::vector<SnapshotEntry>& entries() const { return entries_; }
  static std::string file_name(int index);

private:
  struct FieldShape {
    std::string name;
    int components;
    bool integral;
  };
  void write_index() const;

  std::string directory_;
  int dimension_;
  bool writes_;
  int particles_ = 0;
  std::vector<FieldShape> shapes_;
  std::vector<SnapshotEntry> entries_;
  std::vector<int> counts_;
};

// name.h5 and name.xdmf for particles that do not move (walls): their positions only.
void write_static_particles(const std::string& directory, const std::string& name,
                            const HostField& x, int dimension);

} // namespace tensio
