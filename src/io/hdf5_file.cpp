#include "io/hdf5_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <stdexcept>

namespace tensio {
namespace {

void check(long long status, const std::string& what, const std::string& path) {
  if (status < 0)
    throw std::runtime_error(path + ": HDF5 could not " + what);
}

// Silences HDF5's own error stack printing: failures become exceptions with our message.
struct QuietErrors {
  QuietErrors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
[[maybe_unused]] const QuietErrors quiet;

} // namespace

Hdf5File Hdf5File::create(const std::string& path) {
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  check(id, "create the file", path);
  return Hdf5File(id, path);
}

Hdf5File Hdf5File::open(const std::string& path) {
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  check(id, "open the file", path);
  return Hdf5File(id, path);
}

Hdf5File::Hdf5File(Hdf5File&& other) noexcept : id_(other.id_), path_(std::move(other.path_)) {
  other.id_ = -1;
}

Hdf5File::~Hdf5File() {
  if (id_ >= 0)
    H5Fclose(id_);
}

void Hdf5File::write(const HostField& field, int components_out, Checksum checksum) {
  const int n = field.count();
  const int out = std::max(components_out, field.components);
  hsize_t dims[2] = {static_cast<hsize_t>(n), static_cast<hsize_t>(out)};
  const int rank = out == 1 ? 1 : 2;
  const hid_t space = H5Screate_simple(rank, dims, nullptr);
  const hid_t type = field.integral ? H5T_NATIVE_INT : H5T_NATIVE_DOUBLE;
  const hid_t file_type = field.integral ? H5T_STD_I32LE : H5T_IEEE_F64LE;
  const hid_t create = H5Pcreate(H5P_DATASET_CREATE);
  if (checksum == Checksum::fletcher32 && n > 0) {
    // chunks of at most 2^16 rows: HDF5's chunks must stay below 4 GB
    hsize_t chunk[2] = {std::min<hsize_t>(dims[0], 65536), dims[1]};
    H5Pset_chunk(create, rank, chunk);
    H5Pset_fletcher32(create);
  }
  const hid_t set =
      H5Dcreate2(id_, field.name.c_str(), file_type, space, H5P_DEFAULT, create, H5P_DEFAULT);
  H5Pclose(create);
  check(set, "create dataset " + field.name, path_);
  herr_t status;
  if (out == field.components) {
    status = field.integral
                 ? H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, field.integer.data())
                 : H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, field.real.data());
  } else {
    std::vector<double> padded(static_cast<std::size_t>(n) * out, 0.0);
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < field.components; ++c)
        padded[static_cast<std::size_t>(i) * out + c] =
            field.real[static_cast<std::size_t>(i) * field.components + c];
    status = H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, padded.data());
  }
  H5Dclose(set);
  H5Sclose(space);
  check(status, "write dataset " + field.name, path_);
}

bool Hdf5File::has(const std::string& name) const {
  return H5Lexists(id_, name.c_str(), H5P_DEFAULT) > 0;
}

std::vector<std::string> Hdf5File::datasets() const {
  H5G_info_t info;
  check(H5Gget_info(id_, &info), "list the root group", path_);
  std::vector<std::string> names;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    const ssize_t size =
        H5Lget_name_by_idx(id_, ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    std::string name(static_cast<std::size_t>(size), '\0');
    H5Lget_name_by_idx(id_, ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), size + 1, H5P_DEFAULT);
    names.push_back(name);
  }
  return names;
}

HostField Hdf5File::read(const std::string& name) const {
  const hid_t set = H5Dopen2(id_, name.c_str(), H5P_DEFAULT);
  check(set, "open dataset " + name, path_);
  const hid_t space = H5Dget_space(set);
  hsize_t dims[2] = {0, 1};
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 1 || rank > 2) {
    H5Sclose(space);
    H5Dclose(set);
    throw std::runtime_error(path_ + ": dataset " + name + " has " + std::to_string(rank) +
                             " dimensions, not 1 or 2");
  }
  H5Sget_simple_extent_dims(space, dims, nullptr);
  if (rank == 2 && dims[1] == 0) {
    H5Sclose(space);
    H5Dclose(set);
    throw std::runtime_error(path_ + ": dataset " + name + " has rows of no component");
  }
  const hid_t type = H5Dget_type(set);
  HostField f;
  f.name = name;
  f.components = rank == 2 ? static_cast<int>(dims[1]) : 1;
  f.integral = H5Tget_class(type) == H5T_INTEGER;
  const std::size_t count = static_cast<std::size_t>(dims[0]) * f.components;
  herr_t status;
  if (f.integral) {
    f.integer.resize(count);
    status = H5Dread(set, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, f.integer.data());
  } else {
    f.real.resize(count);
    status = H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, f.real.data());
  }
  const hid_t create = H5Dget_create_plist(set);
  const bool checksummed = H5Pget_nfilters(create) > 0;
  H5Pclose(create);
  H5Tclose(type);
  H5Sclose(space);
  H5Dclose(set);
  if (status < 0 && checksummed)
    throw std::runtime_error(path_ + ": dataset " + name +
                             " fails its Fletcher32 checksum: the file is corrupted");
  check(status, "read dataset " + name, path_);
  return f;
}

void Hdf5File::set_attribute(const std::string& name, const std::vector<double>& values) {
  hsize_t dims[1] = {values.size()};
  const hid_t space = values.empty() ? H5Screate(H5S_NULL) : H5Screate_simple(1, dims, nullptr);
  const hid_t attr = H5Acreate2(id_, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  check(attr, "create attribute " + name, path_);
  const herr_t status = values.empty() ? 0 : H5Awrite(attr, H5T_NATIVE_DOUBLE, values.data());
  H5Aclose(attr);
  H5Sclose(space);
  check(status, "write attribute " + name, path_);
}

void Hdf5File::set_attribute(const std::string& name, double value) {
  set_attribute(name, std::vector<double>{value});
}

void Hdf5File::set_attribute(const std::string& name, long value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(id_, name.c_str(), H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  check(attr, "create attribute " + name, path_);
  const long long v = value;
  const herr_t status = H5Awrite(attr, H5T_NATIVE_LLONG, &v);
  H5Aclose(attr);
  H5Sclose(space);
  check(status, "write attribute " + name, path_);
}

void Hdf5File::set_attribute(const std::string& name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, std::max<std::size_t>(value.size(), 1));
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(id_, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  check(attr, "create attribute " + name, path_);
  std::string padded = value.empty() ? std::string(1, '\0') : value;
  const herr_t status = H5Awrite(attr, type, padded.data());
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  check(status, "write attribute " + name, path_);
}

std::vector<double> Hdf5File::numbers(const std::string& name) const {
  const hid_t attr = H5Aopen(id_, name.c_str(), H5P_DEFAULT);
  check(attr, "open attribute " + name, path_);
  const hid_t space = H5Aget_space(attr);
  const hssize_t count = H5Sget_simple_extent_npoints(space);
  std::vector<double> values(count > 0 ? static_cast<std::size_t>(count) : 0);
  const herr_t status = values.empty() ? 0 : H5Aread(attr, H5T_NATIVE_DOUBLE, values.data());
  H5Sclose(space);
  H5Aclose(attr);
  check(status, "read attribute " + name, path_);
  return values;
}

double Hdf5File::number(const std::string& name) const {
  const auto values = numbers(name);
  if (values.size() != 1)
    throw std::runtime_error(path_ + ": attribute " + name + " is not a single number");
  return values[0];
}

long Hdf5File::integer(const std::string& name) const {
  const hid_t attr = H5Aopen(id_, name.c_str(), H5P_DEFAULT);
  check(attr, "open attribute " + name, path_);
  long long v = 0;
  const herr_t status = H5Aread(attr, H5T_NATIVE_LLONG, &v);
  H5Aclose(attr);
  check(status, "read attribute " + name, path_);
  return static_cast<long>(v);
}

std::string Hdf5File::text(const std::string& name) const {
  const hid_t attr = H5Aopen(id_, name.c_str(), H5P_DEFAULT);
  check(attr, "open attribute " + name, path_);
  const hid_t type = H5Aget_type(attr);
  std::string value;
  herr_t status;
  if (H5Tis_variable_str(type) > 0) { // as h5py writes a str: HDF5 allocates the text
    char* text = nullptr;
    status = H5Aread(attr, type, &text);
    value = status >= 0 && text ? text : "";
    H5free_memory(text);
  } else {
    value.assign(H5Tget_size(type), '\0');
    status = H5Aread(attr, type, value.data());
  }
  H5Tclose(type);
  H5Aclose(attr);
  check(status, "read attribute " + name, path_);
  while (!value.empty() && value.back() == '\0')
    value.pop_back();
  return value;
}

} // namespace tensio
