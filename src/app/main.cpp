// The tensio command line: run, check, info, keys.
#include "app/bench.hpp"
#include "app/prepare.hpp"
#include "app/run_case.hpp"
#include "app/run_memory.hpp"
#include "app/summary.hpp"
#include "core/plan.hpp"
#include "kernels/compat.hpp"
#include "parallel/ranks.hpp"
#include "scene/initial_state.hpp"
#include "scene/parse.hpp"
#include "scene/schema.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

constexpr const char* version = "0.1.0";

// Kokkos for the lifetime of a command, with an optional thread count.
class KokkosSession {
public:
  explicit KokkosSession(int threads) {
    args_.push_back("tensio");
    if (threads > 0)
      args_.push_back(tensio::compat::threads_argument(threads));
    for (auto& a : args_)
      argv_.push_back(a.data());
    // The OpenMP runtime has read its settings before main: without OMP_PROC_BIND it binds no
    // thread, which is what "false" says; setting it only silences Kokkos's advice about it.
    setenv("OMP_PROC_BIND", "false", 0);
    int argc = static_cast<int>(argv_.size());
    Kokkos::initialize(argc, argv_.data());
  }
  ~KokkosSession() { Kokkos::finalize(); }
  KokkosSession(const KokkosSession&) = delete;
  KokkosSession& operator=(const KokkosSession&) = delete;

private:
  std::vector<std::string> args_;
  std::vector<char*> argv_;
};

void print_scene_errors(const tensio::SceneError& e) {
  for (const auto& m : e.messages())
    std::fprintf(stderr, "error: %s\n", m.c_str());
  std::fprintf(stderr, "tensio: the scene has %zu error%s; nothing was run or written\n",
               e.messages().size(), e.messages().size() == 1 ? "" : "s");
}

// Runs a command and turns its errors into the documented exit statuses: 2 for bad input
// (every scene error printed), 1 for anything else. On several ranks every rank reads the same
// input and meets the same refusal, which the first prints; any other error ends every rank, as
// the others may be waiting for the one that failed.
template <class Command>
int guarded(Command command) {
  const bool prints = tensio::parallel::root();
  try {
    return command();
  } catch (const tensio::SceneError& e) {
    if (prints)
      print_scene_errors(e);
    return tensio::exit_bad_input;
  } catch (const tensio::RefusedRun& e) {
    if (prints)
      std::fprintf(stderr, "error: %s\ntensio: the run is refused; nothing was run or written\n",
                   e.what());
    return tensio::exit_bad_input;
  } catch (const std::exception& e) {
    if (!tensio::parallel::distributed()) {
      std::fprintf(stderr, "tensio: %s\n", e.what());
      return tensio::exit_error;
    }
    std::fprintf(stderr, "tensio: rank %d of %d: %s\n", tensio::parallel::rank(),
                 tensio::parallel::size(), e.what());
    tensio::parallel::abort(tensio::exit_error);
  }
}

void print_header(const tensio::Prepared& p) {
  const auto& s = p.scene;
  std::fprintf(stderr,
               "tensio: case %s: %dD, %ld particles (and %.0f wall particles), dx = %g m, kernel "
               "%s%s, h = %g m, r_c = %g m (%g dx), c0 = %g m/s\n",
               s.name.c_str(), s.dimension, p.particles, p.budget.wall_particles, s.dx,
               s.kernel.c_str(),
               s.normalise_gradient ? " (gradient normalised on the lattice)" : "", s.h,
               s.support_radius, s.support_over_dx, p.c0);
  std::fprintf(stderr, "%s%s", p.plan.describe().c_str(), tensio::describe(p.budget).c_str());
}

} // namespace

int main(int argc, char** argv) {
  // MPI when a launcher started the program (mpirun -np N tensio run ...), before anything else
  tensio::parallel::Session ranks(&argc, &argv);
  CLI::App app{"Tensio: SPH for free-surface flows with surface tension, on Kokkos"};
  app.require_subcommand(1);
  app.set_version_flag("--version", version);

  std::string file, out_dir, restart;
  std::vector<std::string> overrides;
  bool dry_run = false, quiet = false, overwrite = false;
  int threads = 0;

  auto* run = app.add_subcommand("run", "Run a scene");
  run->add_option("scene", file, "Scene file (TOML)")->required();
  run->add_option("--out", out_dir, "Output directory (default: results/<case name>)");
  run->add_option("--set", overrides, "Override a key: section.key=value (repeatable)");
  run->add_option("--restart", restart, "Continue from a checkpoint.h5");
  run->add_flag("--overwrite", overwrite,
                "Replace the results already in the output directory (it is cleared first)");
  run->add_flag("--dry-run", dry_run, "Validate, print the plan and exit");
  run->add_flag("--quiet,-q", quiet, "No progress output");
  run->add_option("--threads", threads,
                  "Threads for the OpenMP backend (default: OMP_NUM_THREADS)");

  auto* check = app.add_subcommand("check", "Validate a scene and print its plan");
  check->add_option("scene", file, "Scene file (TOML)")->required();
  check->add_option("--set", overrides, "Override a key: section.key=value (repeatable)");

  auto* info = app.add_subcommand("info", "Kokkos version, backend, threads and device");
  info->add_option("--threads", threads, "Threads for the OpenMP backend");

  tensio::BenchOptions bench_options;
  std::string particles = "1e4,1e5,1e6";
  auto* bench = app.add_subcommand("bench", "Throughput of every stage of a case, scaled to "
                                            "several particle counts");
  bench->add_option("scene", bench_options.scene, "Scene file to scale")->required();
  bench->add_option("--particles", particles, "Comma-separated particle counts (1e4,1e5,1e6)");
  bench->add_option("--steps", bench_options.steps, "Timed steps per count (20)");
  bench->add_option("--set", bench_options.overrides, "Override a key (repeatable)");
  bench->add_option("--out", bench_options.out, "JSON file (a .md table is written beside it)");
  bench->add_option("--threads", threads, "Threads for the OpenMP backend");
  bench->add_flag("--detection", bench_options.detection,
                  "Time each detection method on the case's particles (the paper's figure 2)");

  auto* keys = app.add_subcommand("keys", "Every scene key with its type, unit and default, as the "
                                          "Markdown table of cases/README.md");

  CLI11_PARSE(app, argc, argv);

  if (*keys) {
    std::cout << tensio::keys_markdown();
    return 0;
  }
  if (*bench) {
    return guarded([&]() {
      std::stringstream list(particles);
      for (std::string item; std::getline(list, item, ',');)
        bench_options.particles.push_back(std::stod(item));
      if (tensio::parallel::distributed())
        throw tensio::RefusedRun("tensio bench runs on one rank (without mpirun)");
      KokkosSession kokkos(threads);
      return tensio::run_bench(bench_options);
    });
  }
  if (*info) {
    KokkosSession kokkos(threads);
    std::cout << "tensio " << version << "\n" << tensio::execution_json().dump(2) << "\n";
    Kokkos::print_configuration(std::cout, true);
    return 0;
  }
  if (overwrite && !restart.empty()) {
    std::fprintf(stderr, "error: --overwrite and --restart: a restart continues the results of "
                         "its output directory\ntensio: nothing was run or written\n");
    return tensio::exit_bad_input;
  }
  return guarded([&]() {
    const bool only_check = *check || dry_run;
    const tensio::Prepared p =
        tensio::prepare(file, overrides, tensio::run_memory(),
                        only_check ? tensio::Lattice::count : tensio::Lattice::make);
    if (only_check) {
      if (tensio::parallel::root()) {
        print_header(p);
        std::fprintf(stderr, "tensio: %s is valid\n", file.c_str());
      }
      return 0;
    }
    tensio::RunOptions options;
    options.out_dir = out_dir.empty() ? "results/" + p.scene.name : out_dir;
    options.restart = restart;
    options.quiet = quiet || !tensio::parallel::root(); // the first rank speaks for all
    options.overwrite = overwrite;
    if (!options.quiet)
      print_header(p);
    KokkosSession kokkos(threads);
    return tensio::dispatch_run(p.scene, p.plan, p.initial, p.c0, options);
  });
}
