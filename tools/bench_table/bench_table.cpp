// Measures the construction table's two costs: building it offline and opening it at run
// time. Prints, for one prefs file (compRobots.prefs by default):
//   - `ecgc build` wall time (median and min over several builds, each a fresh process)
//     and the table's size;
//   - Table::open median and p95 over many opens with the file in the page cache (warm),
//     with the checksum alone and the map + page touch alone for comparison;
//   - Table::open median over opens right after the file's pages were dropped from the
//     page cache with posix_fadvise(DONTNEED) (cold; the residency check says whether the
//     kernel really dropped them).
//
//   bench_table [--prefs FILE] [--builds N] [--opens N] [--cold N] [--table OUT.ecgt]
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "construe/bench/stats.hpp"
#include "construe/process/process.hpp"
#include "construe/table/table.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  std::string prefs = CONSTRUE_SHARED_DIR "/ecg-grammars/compRobots.prefs";
  std::string table = "/tmp/bench_table.ecgt";
  int builds = 5, opens = 2000, cold = 20;
};

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string k = argv[i], v = argv[i + 1];
    if (k == "--prefs")
      o.prefs = v;
    else if (k == "--table")
      o.table = v;
    else if (k == "--builds")
      o.builds = std::max(1, std::atoi(v.c_str()));
    else if (k == "--opens")
      o.opens = std::max(1, std::atoi(v.c_str()));
    else if (k == "--cold")
      o.cold = std::max(1, std::atoi(v.c_str()));
    else
      return false;
  }
  return argc % 2 == 1;
}

// Runs `ecgc build` `n` times; returns the wall times in ms, or nothing if a build failed.
std::vector<double> time_builds(const Options& o) {
  const std::vector<std::string> argv{ECGC_PATH, "build", o.prefs, "-o", o.table};
  std::vector<double> times;
  for (int i = 0; i < o.builds; ++i) {
    auto t0 = Clock::now();
    auto built = construe::process::run(argv);
    if (!built || !built.value().ok()) return {};
    times.push_back(ms_since(t0));
  }
  return times;
}

// This thread's CPU time in ms: unlike wall time, it leaves out the time the thread was
// preempted, which on a busy machine dominates the tail of the wall-time distribution.
double cpu_ms() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

// Wall times of `n` opens; their CPU times go to `cpu` when given.
std::vector<double> time_opens(const std::string& path, int n, std::vector<double>* cpu = nullptr) {
  std::vector<double> times;
  for (int i = 0; i < n; ++i) {
    double c0 = cpu_ms();
    auto t0 = Clock::now();
    auto t = construe::Table::open(path);
    times.push_back(ms_since(t0));
    if (cpu) cpu->push_back(cpu_ms() - c0);
    if (!t) {
      std::fprintf(stderr, "bench_table: %s\n", t.error().message.c_str());
      return {};
    }
  }
  return times;
}

// The parts of an open that do not depend on the loader's code: mapping the file and
// touching every page, and hashing the bytes after the header.
void time_parts(const std::string& path, int n, double& map_ms, double& hash_ms) {
  int fd = ::open(path.c_str(), O_RDONLY);
  struct stat st {};
  ::fstat(fd, &st);
  auto size = static_cast<std::size_t>(st.st_size);
  std::vector<double> maps, hashes;
  volatile unsigned sink = 0;
  for (int i = 0; i < n; ++i) {
    auto t0 = Clock::now();
    void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < size; k += 4096)
      sink = sink + b[k];
    maps.push_back(ms_since(t0));
    t0 = Clock::now();
    sink = sink + static_cast<unsigned>(
                      construe::table_checksum({reinterpret_cast<const std::byte*>(b), size}));
    hashes.push_back(ms_since(t0));
    ::munmap(p, size);
  }
  ::close(fd);
  map_ms = construe::bench::quantile(maps, 0.5);
  hash_ms = construe::bench::quantile(hashes, 0.5);
}

// Drops the file's pages from the page cache; returns the fraction still resident.
double drop_cache(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY);
  struct stat st {};
  ::fstat(fd, &st);
  auto size = static_cast<std::size_t>(st.st_size);
  ::posix_fadvise(fd, 0, 0, POSIX_FADV_DONTNEED);
  void* p = ::mmap(nullptr, size, PROT_READ, MAP_SHARED, fd, 0);
  std::size_t pages = (size + 4095) / 4096, resident = 0;
  std::vector<unsigned char> vec(pages);
  if (p != MAP_FAILED && ::mincore(p, size, vec.data()) == 0) {
    for (unsigned char v : vec)
      resident += v & 1u;
  }
  if (p != MAP_FAILED) ::munmap(p, size);
  ::close(fd);
  return static_cast<double>(resident) / static_cast<double>(pages);
}

// Prints what the table holds; the Table is closed again so that its pages can be dropped.
bool print_table(const Options& o) {
  auto table = construe::Table::open(o.table);
  if (!table) {
    std::fprintf(stderr, "bench_table: %s\n", table.error().message.c_str());
    return false;
  }
  const construe::Table& t = table.value();
  std::printf("grammar   %s\n", o.prefs.c_str());
  std::printf(
      "table     %zu bytes; %zu types, %zu constructions, %zu word forms, %zu analyses, "
      "%zu strings\n",
      t.size_bytes(), t.types().size(), t.constructions().size(), t.forms().size(),
      t.all_analyses().size(), t.string_count());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    std::fprintf(stderr,
                 "usage: bench_table [--prefs FILE] [--builds N] [--opens N] [--cold N] "
                 "[--table OUT.ecgt]\n");
    return 2;
  }
  std::vector<double> builds = time_builds(o);
  if (builds.empty()) {
    std::fprintf(stderr, "bench_table: ecgc build %s failed\n", o.prefs.c_str());
    return 1;
  }
  if (!print_table(o)) return 1;
  double build_min = *std::min_element(builds.begin(), builds.end());
  std::printf("build     median %.1f ms, min %.1f ms over %d runs of ecgc build\n",
              construe::bench::quantile(builds, 0.5), build_min, o.builds);

  time_opens(o.table, 50);  // warm the page cache and the allocator
  std::vector<double> warm_cpu;
  std::vector<double> warm = time_opens(o.table, o.opens, &warm_cpu);
  if (warm.empty()) return 1;
  double map_ms = 0, hash_ms = 0;
  time_parts(o.table, 200, map_ms, hash_ms);
  double p50 = construe::bench::quantile(warm, 0.5), p95 = construe::bench::quantile(warm, 0.95);
  std::printf("open warm median %.3f ms, p95 %.3f ms, max %.3f ms over %d opens (wall time)\n", p50,
              p95, *std::max_element(warm.begin(), warm.end()), o.opens);
  double cpu50 = construe::bench::quantile(warm_cpu, 0.5),
         cpu95 = construe::bench::quantile(warm_cpu, 0.95);
  std::printf("          median %.3f ms, p95 %.3f ms (CPU time of the opening thread)\n", cpu50,
              cpu95);
  std::printf(
      "  of which, measured apart: map + touch every page %.3f ms, XXH3-64 checksum %.3f ms\n",
      map_ms, hash_ms);

  std::vector<double> cold;
  double resident = 0;
  for (int i = 0; i < o.cold; ++i) {
    resident = std::max(resident, drop_cache(o.table));
    std::vector<double> one = time_opens(o.table, 1);
    if (one.empty()) return 1;
    cold.push_back(one[0]);
  }
  double cold50 = construe::bench::quantile(cold, 0.5);
  std::printf(
      "open cold median %.3f ms, max %.3f ms over %d opens (at most %.0f%% of the pages "
      "were still cached before an open)\n",
      cold50, *std::max_element(cold.begin(), cold.end()), o.cold, resident * 100);
  return 0;
}
