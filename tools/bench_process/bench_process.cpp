// bench_process [--runs N] [--warmup N] [--items N] [--input FILE] [--figure NAME] -- PROGRAM
// [ARG ...]: how long a whole program takes, start-up included. It runs the program (from
// an argument vector, no shell) `warmup` times untimed, then `runs` times, each with FILE
// (or nothing) on its standard input, and prints the median, 10th and 90th percentile of
// the wall time and of the processor time the program used (user + system, from the
// kernel's accounting of the finished child), so that a figure taken while other work
// shares the cores can be read beside one taken on an idle machine. With --items N the
// figures are N divided by the time instead (items per second). With --figure NAME it also
// prints `figure` lines for tools/bench. A run that exits with a status other than 0 or 1
// stops the benchmark: its figure would time a failure.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "construe/bench/stats.hpp"
#include "construe/process/process.hpp"

namespace {

using construe::bench::Spread;
using construe::bench::spread;

double children_cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_CHILDREN, &ru);
  auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6;
  };
  return seconds(ru.ru_utime) + seconds(ru.ru_stime);
}

void print(const char* what, const char* unit, const std::string& figure, const char* better,
           const Spread& s) {
  std::printf("%-5s median %10.3f %s   p10 %10.3f   p90 %10.3f\n", what, s.median, unit, s.p10,
              s.p90);
  if (!figure.empty())
    std::printf("figure\t%s.%s\t%.4g\t%.4g\t%.4g\t%s\t%s\n", figure.c_str(), what, s.median, s.p10,
                s.p90, unit, better);
}

int usage() {
  std::fprintf(stderr,
               "usage: bench_process [--runs N] [--warmup N] [--items N] [--input FILE] "
               "[--figure NAME] -- PROGRAM [ARG ...]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 20, warmup = 2;
  double items = 0;
  std::string input_file, figure;
  int i = 1;
  for (; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") {
      ++i;
      break;
    }
    if (i + 1 >= argc) return usage();
    if (a == "--runs") {
      runs = std::atoi(argv[++i]);
    } else if (a == "--warmup") {
      warmup = std::atoi(argv[++i]);
    } else if (a == "--items") {
      items = std::atof(argv[++i]);
    } else if (a == "--input") {
      input_file = argv[++i];
    } else if (a == "--figure") {
      figure = argv[++i];
    } else {
      return usage();
    }
  }
  if (i >= argc || runs < 1 || warmup < 0) return usage();
  const std::vector<std::string> command(argv + i, argv + argc);
  construe::process::Options options;
  if (!input_file.empty()) {
    std::ifstream in(input_file, std::ios::binary);
    if (!in) return std::fprintf(stderr, "bench_process: cannot read %s\n", input_file.c_str()), 2;
    std::ostringstream text;
    text << in.rdbuf();
    options.input = text.str();
  }
  std::vector<double> wall, cpu;
  for (int r = 0; r < warmup + runs; ++r) {
    const double cpu0 = children_cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    auto finished = construe::process::run(command, options);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!finished) {
      std::fprintf(stderr, "bench_process: %s\n", finished.error().message.c_str());
      return 2;
    }
    if (finished.value().exit_code != 0 && finished.value().exit_code != 1) {
      std::fprintf(stderr, "bench_process: %s exited with %d:\n%s\n", command[0].c_str(),
                   finished.value().exit_code, finished.value().err.c_str());
      return 2;
    }
    if (r < warmup) continue;
    const double used = children_cpu_seconds() - cpu0;
    wall.push_back(items > 0 ? items / seconds : seconds * 1e3);
    cpu.push_back(items > 0 ? items / used : used * 1e3);
  }
  std::printf("%d runs after %d warm-up of", runs, warmup);
  for (const std::string& c : command)
    std::printf(" %s", c.c_str());
  std::printf("\n");
  const char* unit = items > 0 ? "items/s" : "ms";
  const char* better = items > 0 ? "higher" : "lower";
  print("wall", unit, figure, better, spread(wall));
  print("cpu", unit, figure, better, spread(cpu));
  return 0;
}
