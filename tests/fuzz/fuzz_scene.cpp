// A seeded mutation fuzzer of the scene reader, as `tensio check` runs it (parse, plan, budget,
// lattice count, c0): every input must end in acceptance or a scene error, the same on every
// call, within a time bound, with no crash (built with -fsanitize=address,undefined in CI, no
// sanitizer report either). The kept corpus (tests/fuzz/corpus) is run first: the inputs that
// once failed.
//
//   fuzz_scene --seeds DIR... --corpus DIR --work DIR [--iterations N] [--seconds S] [--seed K]
//
// Exit 0 when nothing was found; else the input is left in WORK/input.toml and the finding
// printed, exit 1.
#include "app/prepare.hpp"
#include "scene/parse.hpp"
#include "scene/schema.hpp"

#include <csignal>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using tensio::Lattice;
using tensio::Memory;

// The limit on one evaluation: far above what the slowest accepted scene needs.
constexpr unsigned seconds_per_input = 20;
std::string input_path; // for the watchdog

void on_alarm(int) {
  const char message[] = "fuzz_scene: an input took too long (a hang): see the work directory\n";
  [[maybe_unused]] const auto written = write(2, message, sizeof message - 1);
  _exit(1);
}

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The outcome of one evaluation, as text: identical inputs must give identical text.
std::string evaluate(const std::string& file) {
  const Memory memory{2e9, "host"}; // fixed, so that no outcome depends on this machine
  try {
    const tensio::Prepared p = tensio::prepare(file, {}, memory, Lattice::count);
    return "accepted: " + std::to_string(p.particles) + " particles, c0 " + std::to_string(p.c0);
  } catch (const tensio::SceneError& e) {
    return std::string("scene error: ") + e.what();
  }
}

const std::vector<std::string> values = {"0",
                                         "-1",
                                         "1",
                                         "2",
                                         "3",
                                         "1e-300",
                                         "1e300",
                                         "-1e300",
                                         "nan",
                                         "inf",
                                         "-inf",
                                         "1e-12",
                                         "9007199254740993",
                                         "-9223372036854775807",
                                         "9223372036854775807",
                                         "2147483648",
                                         "1e9",
                                         "0.5",
                                         "\"\"",
                                         "\"x\"",
                                         "true",
                                         "false",
                                         "[]",
                                         "[1.0]",
                                         "[1.0, 2.0]",
                                         "[1.0, 2.0, 3.0]",
                                         "[1e300, -1e300]",
                                         "[0, 0]",
                                         "{}",
                                         "\"../x\"",
                                         "1979-05-27",
                                         "[\"a\", 1]",
                                         "0x7fffffff"};

class Mutator {
public:
  explicit Mutator(unsigned seed) : rng_(seed) {}

  std::string mutate(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
      lines.push_back(l);
    const int count = 1 + pick(4);
    for (int m = 0; m < count; ++m)
      mutate_once(lines);
    std::string out;
    for (const auto& l : lines)
      out += l + "\n";
    return out;
  }

private:
  int pick(std::size_t n) {
    return n == 0 ? 0
                  : static_cast<int>(std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_));
  }
  const std::string& any_value() { return values[pick(values.size())]; }

  void mutate_once(std::vector<std::string>& lines) {
    const auto& keys = tensio::scene_keys();
    const int what = pick(7);
    if (lines.empty() || what == 0) { // a known key with any value, in its section
      const auto& k = keys[pick(keys.size())];
      const auto dot = k.path.find('.');
      std::string value = any_value();
      if (!k.choices.empty() && pick(2) == 0)
        value = k.type == tensio::ValueType::string
                    ? "\"" + k.choices[pick(k.choices.size())] + "\""
                    : k.choices[pick(k.choices.size())];
      lines.push_back("[" + k.path.substr(0, dot) + "]");
      lines.push_back(k.path.substr(dot + 1) + " = " + value);
      return;
    }
    auto& line = lines[pick(lines.size())];
    const auto eq = line.find('=');
    switch (what) {
    case 1: // another value
      if (eq != std::string::npos)
        line = line.substr(0, eq + 1) + " " + any_value();
      break;
    case 2: // a number scaled by a power of ten
      if (eq != std::string::npos)
        line += "e" + std::to_string(pick(700) - 350);
      break;
    case 3:
      lines.erase(lines.begin() + pick(lines.size()));
      break;
    case 4:
      lines.insert(lines.begin() + pick(lines.size()), lines[pick(lines.size())]);
      break;
    case 5: // a byte changed, inserted or removed
      if (!line.empty()) {
        const std::size_t at = pick(line.size());
        const int how = pick(3);
        const char c = static_cast<char>(pick(95) + 32);
        if (how == 0)
          line[at] = c;
        else if (how == 1)
          line.insert(line.begin() + static_cast<long>(at), c);
        else
          line.erase(at, 1);
      }
      break;
    default:
      std::swap(line, lines[pick(lines.size())]);
    }
  }

  std::mt19937 rng_;
};

// Evaluates text twice: the problem ("" when both calls agree and end as accepted or a scene
// error) and the outcome.
struct Result {
  std::string problem, outcome;
};
Result check(const std::string& text) {
  { std::ofstream(input_path) << text; }
  alarm(seconds_per_input);
  Result r;
  try {
    r.outcome = evaluate(input_path);
    const std::string again = evaluate(input_path);
    if (again != r.outcome)
      r.problem = "two calls disagree:\n  " + r.outcome + "\n  " + again;
  } catch (const std::exception& e) {
    r.problem = std::string("an exception that is not a scene error: ") + e.what();
  }
  alarm(0);
  return r;
}

} // namespace

int main(int argc, char** argv) {
  std::vector<fs::path> seed_dirs;
  fs::path corpus, work;
  long iterations = 1000;
  double seconds = 0.0;
  unsigned seed = 1;
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string flag = argv[a], value = argv[a + 1];
    if (flag == "--seeds")
      seed_dirs.emplace_back(value);
    else if (flag == "--corpus")
      corpus = value;
    else if (flag == "--work")
      work = value;
    else if (flag == "--iterations")
      iterations = std::stol(value);
    else if (flag == "--seconds")
      seconds = std::stod(value);
    else if (flag == "--seed")
      seed = static_cast<unsigned>(std::stoul(value));
  }
  if (work.empty() || seed_dirs.empty()) {
    std::fprintf(stderr, "usage: fuzz_scene --seeds DIR... --corpus DIR --work DIR "
                         "[--iterations N] [--seconds S] [--seed K]\n");
    return 2;
  }
  fs::create_directories(work);
  input_path = (work / "input.toml").string();
  std::signal(SIGALRM, on_alarm);

  std::vector<std::string> seeds;
  for (const auto& dir : seed_dirs)
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".toml")
        seeds.push_back(read(e.path()));
  std::vector<fs::path> kept;
  if (!corpus.empty() && fs::exists(corpus))
    for (const auto& e : fs::directory_iterator(corpus))
      if (e.path().extension() == ".toml")
        kept.push_back(e.path());
  std::sort(kept.begin(), kept.end());
  for (const auto& file : kept)
    if (const Result r = check(read(file)); !r.problem.empty()) {
      std::fprintf(stderr, "fuzz_scene: corpus input %s: %s\n", file.c_str(), r.problem.c_str());
      return 1;
    }

  Mutator mutator(seed);
  const auto start = std::chrono::steady_clock::now();
  long done = 0, accepted = 0;
  while (seconds > 0.0
             ? std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() <
                   seconds
             : done < iterations) {
    std::string text = seeds[static_cast<std::size_t>(done) % seeds.size()];
    text = mutator.mutate(text);
    const Result r = check(text);
    if (!r.problem.empty()) {
      std::fprintf(stderr, "fuzz_scene: input %ld (seed %u), kept in %s: %s\n--- input ---\n%s",
                   done, seed, input_path.c_str(), r.problem.c_str(), text.c_str());
      return 1;
    }
    accepted += r.outcome.rfind("accepted", 0) == 0 ? 1 : 0;
    ++done;
  }
  std::printf("fuzz_scene: %zu corpus inputs and %ld mutated inputs (%ld accepted; seed %u, "
              "%.1f s): no crash, hang or disagreement\n",
              kept.size(), done, accepted, seed,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;
}
