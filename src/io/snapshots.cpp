#include "io/snapshots.hpp"

#include "io/hdf5_file.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tensio {
namespace {

// The cells of the particles, one vertex each: 0 .. n - 1. Without them in the XDMF, ParaView's
// default (Xdmf3) reader makes no cells and its default representation draws nothing.
HostField connectivity(int n) {
  HostField f{"connectivity", 1, true, {}, {}};
  f.integer.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    f.integer[static_cast<std::size_t>(i)] = i;
  return f;
}

std::string polyvertex(int n, const std::string& file, const std::string& indent) {
  std::ostringstream x;
  x << indent << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
    << "\" NodesPerElement=\"1\">\n"
    << indent << " <DataItem Dimensions=\"" << n
    << "\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << file
    << ":/connectivity</DataItem>\n"
    << indent << "</Topology>\n";
  return x.str();
}

} // namespace

SnapshotWriter::SnapshotWriter(std::string directory, int dimension, bool writes)
    : directory_(std::move(directory)), dimension_(dimension), writes_(writes) {}

std::string SnapshotWriter::file_name(int index) {
  char name[32];
  std::snprintf(name, sizeof(name), "particles_%06d.h5", index);
  return name;
}

void SnapshotWriter::resume(const std::vector<SnapshotEntry>& earlier) {
  for (const auto& e : earlier) {
    const auto path = std::filesystem::path(directory_) / file_name(e.index);
    if (!std::filesystem::exists(path))
      continue;
    entries_.push_back(e);
    counts_.push_back(Hdf5File::open(path.string()).read("id").count());
  }
}

void SnapshotWriter::write(const HostFields& fields, long step, double time) {
  const int index = entries_.empty() ? 0 : entries_.back().index + 1;
  if (!writes_) {
    entries_.push_back({index, step, time});
    counts_.push_back(fields.empty() ? 0 : fields.front().count());
    return;
  }
  const std::string path = (std::filesystem::path(directory_) / file_name(index)).string();
  {
    Hdf5File file = Hdf5File::create(path + ".part");
    file.set_attribute("time", time);
    file.set_attribute("step", step);
    file.set_attribute("dimension", static_cast<long>(dimension_));
    shapes_.clear();
    file.write(connectivity(fields.empty() ? 0 : fields.front().count()), 1);
    for (const auto& f : fields) {
      const int out = f.components == dimension_ && !f.integral ? 3 : f.components;
      file.write(f, out);
      shapes_.push_back({f.name, out, f.integral});
    }
  }
  std::filesystem::rename(path + ".part", path);
  particles_ = fields.empty() ? 0 : fields.front().count();
  entries_.push_back({index, step, time});
  counts_.push_back(particles_);
  write_index();
}

void SnapshotWriter::write_index() const {
  std::ostringstream x;
  x.precision(17);
  x << "<?xml version=\"1.0\" ?>\n"
    << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
    << "<Xdmf Version=\"2.0\">\n <Domain>\n"
    << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    const auto& e = entries_[k];
    const int n = counts_[k];
    const std::string file = file_name(e.index);
    x << "   <Grid Name=\"step_" << e.step << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << e.time << "\"/>\n"
      << polyvertex(n, file, "    ") << "    <Geometry GeometryType=\"XYZ\">\n"
      << "     <DataItem Dimensions=\"" << n
      << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << file << ":/x</DataItem>\n"
      << "    </Geometry>\n";
    for (const auto& s : shapes_) {
      if (s.name == "x")
        continue;
      const char* type = s.components == 1 ? "Scalar" : (s.components == 3 ? "Vector" : "Matrix");
      x << "    <Attribute Name=\"" << s.name << "\" AttributeType=\"" << type
        << "\" Center=\"Node\">\n"
        << "     <DataItem Dimensions=\"" << n
        << (s.components == 1 ? "" : " " + std::to_string(s.components)) << "\" NumberType=\""
        << (s.integral ? "Int" : "Float") << "\" Precision=\"" << (s.integral ? 4 : 8)
        << "\" Format=\"HDF\">" << file << ":/" << s.name << "</DataItem>\n"
        << "    </Attribute>\n";
    }
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  const auto path = std::filesystem::path(directory_) / "particles.xdmf";
  {
    std::ofstream out(path.string() + ".part");
    out << x.str();
  }
  std::filesystem::rename(path.string() + ".part", path);
}

void write_static_particles(const std::string& directory, const std::string& name,
                            const HostField& x, int dimension) {
  const auto dir = std::filesystem::path(directory);
  const auto h5 = dir / (name + ".h5"), xdmf = dir / (name + ".xdmf");
  {
    Hdf5File file = Hdf5File::create(h5.string() + ".part");
    file.set_attribute("dimension", static_cast<long>(dimension));
    file.write(x, 3);
    file.write(connectivity(x.count()), 1);
  }
  std::filesystem::rename(h5.string() + ".part", h5);
  const int n = x.count();
  {
    std::ofstream out(xdmf.string() + ".part");
    out << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
        << "<Xdmf Version=\"2.0\">\n <Domain>\n  <Grid Name=\"" << name
        << "\" GridType=\"Uniform\">\n"
        << polyvertex(n, name + ".h5", "   ") << "   <Geometry GeometryType=\"XYZ\">\n"
        << "    <DataItem Dimensions=\"" << n << " 3\" NumberType=\"Float\" Precision=\"8\" "
        << "Format=\"HDF\">" << name << ".h5:/" << x.name << "</DataItem>\n   </Geometry>\n"
        << "  </Grid>\n </Domain>\n</Xdmf>\n";
  }
  std::filesystem::rename(xdmf.string() + ".part", xdmf);
}

} // namespace tensio
