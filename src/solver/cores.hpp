// How busy the machine's other work keeps its cores, for the factorisation's thread rule
// (factorisation.hpp): between two calls, the cores' busy time (/proc/stat) less this process's
// own CPU time, over the wall time between them. A thread of ours that waits on a core another
// job holds slows the whole factorisation, not just itself (OpenBLAS's threads wait by yielding:
// 2 threads beside a busy core took 70 s where one took 19 s, make bench, "threads under load").
#pragma once
#include <chrono>

namespace fibnet {

// The threads a solve may take where none is asked for (fn-solve --threads auto): at most
// SLURM_CPUS_PER_TASK under Slurm, 1 under make -j (MAKEFLAGS names a jobserver: a solve per
// core), else OMP_THREAD_LIMIT if set, else the cores this process may run on (its affinity:
// taskset, a cpuset), not the machine's.
int auto_threads();

// The MPI ranks a launcher started this process among: Open MPI's OMPI_COMM_WORLD_SIZE (mpirun)
// if it names more than one, else PMI_SIZE (MPICH's mpiexec, Slurm's srun --mpi=pmi2; a launch
// that sets neither, such as srun's PMIx, is not seen), else 1. Each rank runs the same solve, so
// only one that shares its work among them (the multigrid preconditioner, hypre_backend.hpp) may
// be started so.
int launched_ranks();

class CoreWatch {
 public:
  CoreWatch();  // the first sample
  // The cores other processes kept busy since the last call (or since construction), and takes
  // a new sample; negative if unknown (no /proc/stat, or too short an interval to tell).
  double others_busy();

 private:
  struct Sample {
    double busy_s = -1, own_s = 0;  // the cores' busy time and this process's CPU time, seconds
    std::chrono::steady_clock::time_point at;
  };
  static Sample now();
  Sample last_;
};

}  // namespace fibnet
