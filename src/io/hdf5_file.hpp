#pragma once
// A small RAII wrapper over the HDF5 C API: datasets of particle fields and scalar attributes.
#include "core/host_fields.hpp"

#include <string>
#include <vector>

namespace tensio {

class Hdf5File {
public:
  // Creates (truncating) or opens read-only. Throws std::runtime_error naming the path.
  static Hdf5File create(const std::string& path);
  static Hdf5File open(const std::string& path);
  ~Hdf5File();
  Hdf5File(Hdf5File&& other) noexcept;
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;
  Hdf5File& operator=(Hdf5File&&) = delete;

  // Writes /name with shape (count) or (count, components); components_out > components pads
  // each row with zeros (2D vectors stored with 3 components for ParaView). A checksummed
  // dataset is chunked with HDF5's Fletcher32 filter: reading it back verifies every chunk.
  enum class Checksum { none, fletcher32 };
  void write(const HostField& field, int components_out = 0, Checksum checksum = Checksum::none);
  HostField read(const std::string& name) const;
  bool has(const std::string& name) const;
  // The names of the datasets in the root group, in name order.
  std::vector<std::string> datasets() const;

  void set_attribute(const std::string& name, double value);
  void set_attribute(const std::string& name, long value);
  void set_attribute(const std::string& name, const std::string& value);
  void set_attribute(const std::string& name, const std::vector<double>& values);
  double number(const std::string& name) const;
  long integer(const std::string& name) const;
  std::string text(const std::string& name) const;
  std::vector<double> numbers(const std::string& name) const;

private:
  Hdf5File(long long id, std::string path) : id_(id), path_(std::move(path)) {}
  long long id_ = -1;
  std::string path_;
};

} // namespace tensio
