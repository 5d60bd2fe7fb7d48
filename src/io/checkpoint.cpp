#include "io/checkpoint.hpp"

#include "io/hdf5_file.hpp"

#include <filesystem>
#include <stdexcept>

namespace tensio {

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  {
    Hdf5File file = Hdf5File::create(path + ".part");
    file.set_attribute("format", std::string("tensio checkpoint 1"));
    file.set_attribute("case", c.case_name);
    file.set_attribute("kernel", c.kernel);
    file.set_attribute("dimension", static_cast<long>(c.dimension));
    file.set_attribute("step", c.step);
    file.set_attribute("time", c.time);
    file.set_attribute("next_output", c.next_output);
    file.set_attribute("next_diagnostics", c.next_diagnostics);
    file.set_attribute("next_checkpoint", c.next_checkpoint);
    file.set_attribute("output_interval", c.output_interval);
    file.set_attribute("diagnostics_interval", c.diagnostics_interval);
    file.set_attribute("checkpoint_interval", c.checkpoint_interval);
    file.set_attribute("wall_seconds", c.wall_seconds);
    std::vector<double> index, steps, times;
    for (const auto& e : c.snapshots) {
      index.push_back(e.index);
      steps.push_back(static_cast<double>(e.step));
      times.push_back(e.time);
    }
    file.set_attribute("snapshot_index", index);
    file.set_attribute("snapshot_step", steps);
    file.set_attribute("snapshot_time", times);
    for (const auto& f : c.state)
      file.write(f);
  }
  std::filesystem::rename(path + ".part", path);
}

Checkpoint read_checkpoint(const std::string& path, const std::vector<std::string>& field_names) {
  if (!std::filesystem::exists(path))
    throw std::runtime_error(path + ": no such checkpoint");
  Hdf5File file = Hdf5File::open(path);
  try {
    if (file.text("format") != "tensio checkpoint 1")
      throw std::runtime_error("");
  } catch (const std::runtime_error&) {
    throw std::runtime_error(path + ": not a Tensio checkpoint");
  }
  Checkpoint c;
  c.case_name = file.text("case");
  c.kernel = file.text("kernel");
  c.dimension = static_cast<int>(file.integer("dimension"));
  c.step = file.integer("step");
  c.time = file.number("time");
  c.next_output = file.number("next_output");
  c.next_diagnostics = file.number("next_diagnostics");
  c.next_checkpoint = file.number("next_checkpoint");
  c.output_interval = file.number("output_interval");
  c.diagnostics_interval = file.number("diagnostics_interval");
  c.checkpoint_interval = file.number("checkpoint_interval");
  c.wall_seconds = file.number("wall_seconds");
  const auto index = file.numbers("snapshot_index");
  const auto steps = file.numbers("snapshot_step");
  const auto times = file.numbers("snapshot_time");
  for (std::size_t k = 0; k < index.size(); ++k)
    c.snapshots.push_back({static_cast<int>(index[k]), static_cast<long>(steps[k]), times[k]});
  for (const auto& name : field_names) {
    if (!file.has(name))
      throw std::runtime_error(path + ": the checkpoint has no field " + name);
    c.state.push_back(file.read(name));
  }
  return c;
}

} // namespace tensio
