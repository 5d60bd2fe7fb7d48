#include "io/checkpoint.hpp"

#include "io/hdf5_file.hpp"

#include <cstdint>
#include <filesystem>
#include <stdexcept>

namespace tensio {
namespace {

constexpr const char* format = "tensio checkpoint 2";
constexpr auto checksummed = Hdf5File::Checksum::fletcher32;

// FNV-1a over the texts kept as attributes, folded to 32 bits (exact in the double dataset).
double text_checksum(const std::vector<std::string>& texts) {
  std::uint64_t h = 14695981039346656037ull;
  for (const auto& t : texts)
    for (unsigned char c : t + '\0') {
      h ^= c;
      h *= 1099511628211ull;
    }
  return static_cast<double>(static_cast<std::uint32_t>(h ^ (h >> 32)));
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines)
    s += l + "\n";
  return s;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  for (char c : text) {
    if (c == '\n') {
      lines.push_back(line);
      line.clear();
    } else {
      line += c;
    }
  }
  return lines;
}

// The numbers of a checkpoint, in the order of its "numbers" dataset.
std::vector<double*> numbers_of(Checkpoint& c, double& step, double& dimension, double& texts) {
  return {&step,
          &dimension,
          &c.time,
          &c.next_output,
          &c.next_diagnostics,
          &c.next_checkpoint,
          &c.output_interval,
          &c.diagnostics_interval,
          &c.checkpoint_interval,
          &c.correction_fallbacks_max,
          &c.solves,
          &c.solver_iterations,
          &c.solver_max_iterations,
          &c.solver_max_residual,
          &texts};
}

} // namespace

void write_checkpoint(const std::string& path, const Checkpoint& checkpoint) {
  Checkpoint c = checkpoint;
  {
    Hdf5File file = Hdf5File::create(path + ".part");
    file.set_attribute("format", std::string(format));
    file.set_attribute("case", c.case_name);
    file.set_attribute("kernel", c.kernel);
    file.set_attribute("scene", c.scene);
    file.set_attribute("history_labels", join(c.history_labels));
    // outside the checksummed numbers: the one value that differs between identical runs
    file.set_attribute("wall_seconds", c.wall_seconds);
    double step = static_cast<double>(c.step), dimension = c.dimension;
    double texts = text_checksum({c.case_name, c.kernel, c.scene, join(c.history_labels)});
    HostField numbers{"numbers", 1, false, {}, {}};
    for (const double* v : numbers_of(c, step, dimension, texts))
      numbers.real.push_back(*v);
    file.write(numbers, 0, checksummed);
    HostField snapshots{"snapshots", 3, false, {}, {}};
    for (const auto& e : c.snapshots)
      snapshots.real.insert(snapshots.real.end(),
                            {static_cast<double>(e.index), static_cast<double>(e.step), e.time});
    file.write(snapshots, 0, checksummed);
    for (const auto& f : c.state)
      file.write(f, 0, checksummed);
    for (const auto& f : c.history)
      file.write(f, 0, checksummed);
    // set from the kinetic energy, a sum whose last bits may depend on the thread count
    file.write(HostField{"history_kinetic_energy_limit", 1, false, {c.kinetic_energy_limit}, {}}, 0,
               checksummed);
  }
  std::filesystem::rename(path + ".part", path);
}

Checkpoint read_checkpoint(const std::string& path, const std::vector<std::string>& field_names) {
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error(path + ": no such checkpoint");
  Hdf5File file = Hdf5File::open(path);
  std::string found;
  try {
    found = file.text("format");
  } catch (const std::runtime_error&) {
    throw std::runtime_error(path + ": not a Tensio checkpoint");
  }
  if (found != format)
    throw std::runtime_error(path + ": a checkpoint of another format ('" + found + "', not '" +
                             format + "'): it cannot be continued by this version");
  Checkpoint c;
  c.case_name = file.text("case");
  c.kernel = file.text("kernel");
  c.scene = file.text("scene");
  c.history_labels = split(file.text("history_labels"));
  c.wall_seconds = file.number("wall_seconds");
  const HostField numbers = file.read("numbers");
  double step = 0.0, dimension = 0.0, texts = 0.0;
  const auto slots = numbers_of(c, step, dimension, texts);
  if (numbers.real.size() != slots.size())
    throw std::runtime_error(path + ": the checkpoint's numbers are damaged");
  for (std::size_t k = 0; k < slots.size(); ++k)
    *slots[k] = numbers.real[k];
  if (texts != text_checksum({c.case_name, c.kernel, c.scene, join(c.history_labels)}))
    throw std::runtime_error(path + ": the checkpoint's attributes fail their checksum: the file "
                                    "is corrupted");
  c.step = static_cast<long>(step);
  c.dimension = static_cast<int>(dimension);
  const HostField snapshots = file.read("snapshots");
  for (std::size_t k = 0; k + 2 < snapshots.real.size(); k += 3)
    c.snapshots.push_back({static_cast<int>(snapshots.real[k]),
                           static_cast<long>(snapshots.real[k + 1]), snapshots.real[k + 2]});
  for (const auto& name : field_names) {
    if (!file.has(name))
      throw std::runtime_error(path + ": the checkpoint has no field " + name);
    c.state.push_back(file.read(name));
  }
  for (const auto& name : file.datasets())
    if (name == "history_kinetic_energy_limit")
      c.kinetic_energy_limit = file.read(name).real.at(0);
    else if (name.rfind("history_", 0) == 0)
      c.history.push_back(file.read(name));
  return c;
}

void check_state_shapes(const Checkpoint& c, const std::vector<FieldShape>& shapes,
                        const std::string& path) {
  const int count = c.state.empty() ? 0 : c.state.front().count();
  for (const auto& shape : shapes) {
    const HostField* f = find_field(c.state, shape.name);
    if (!f || f->components != shape.components || f->integral != shape.integral ||
        f->count() != count)
      throw std::runtime_error(
          path + ": the checkpoint's field " + shape.name + " is not of this scene's shape (" +
          std::to_string(shape.components) + " components, " +
          (shape.integral ? "integers" : "numbers") + ", " + std::to_string(count) + " particles)");
  }
}

} // namespace tensio
