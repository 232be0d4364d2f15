#include "cores.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <sched.h>
#include <string>
#include <thread>
#include <unistd.h>

namespace fibnet {

namespace {
constexpr double kShortest = 0.05;  // s: /proc/stat counts in ticks of 10 ms; shorter says little
}

int auto_threads() {
  auto positive = [](const char* v) { return v ? std::max(0, std::atoi(v)) : 0; };
  if (const int t = positive(std::getenv("SLURM_CPUS_PER_TASK"))) return t;
  if (const char* mf = std::getenv("MAKEFLAGS"); mf && std::string(mf).find("jobserver") != std::string::npos) return 1;
  if (const int t = positive(std::getenv("OMP_THREAD_LIMIT"))) return t;
  cpu_set_t set;
  if (::sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

int launched_ranks() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* s = std::getenv(v)) {
      char* end = nullptr;
      const long n = std::strtol(s, &end, 10);
      if (end != s && *end == '\0' && n > 1) return static_cast<int>(std::min(n, 1L << 20));
    }
  return 1;
}

CoreWatch::CoreWatch() : last_(now()) {}

CoreWatch::Sample CoreWatch::now() {
  Sample s;
  s.at = std::chrono::steady_clock::now();
  timespec own{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &own);
  s.own_s = static_cast<double>(own.tv_sec) + 1e-9 * static_cast<double>(own.tv_nsec);
  if (std::FILE* f = std::fopen("/proc/stat", "r")) {
    // "cpu  user nice system idle iowait irq softirq steal ...", in clock ticks: busy is all but idle and iowait.
    unsigned long long v[8] = {};
    if (std::fscanf(f, "cpu %llu %llu %llu %llu %llu %llu %llu %llu", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6], &v[7]) == 8) {
      const double tick = 1.0 / static_cast<double>(::sysconf(_SC_CLK_TCK));
      s.busy_s = static_cast<double>(v[0] + v[1] + v[2] + v[5] + v[6] + v[7]) * tick;
    }
    std::fclose(f);
  }
  return s;
}

double CoreWatch::others_busy() {
  const Sample s = now();
  const double wall = std::chrono::duration<double>(s.at - last_.at).count();
  if (wall < kShortest) return -1;  // (keep the earlier sample: the interval grows to one that tells)
  const bool known = s.busy_s >= 0 && last_.busy_s >= 0;
  const double others = known ? ((s.busy_s - last_.busy_s) - (s.own_s - last_.own_s)) / wall : -1;
  last_ = s;
  return known ? std::max(0.0, others) : -1;  // (the ticks' rounding can make it slightly negative)
}

}  // namespace fibnet
