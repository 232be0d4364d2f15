// The solver's plugins (libfibnet_cholmod.so, libfibnet_hypre.so): shared libraries beside the
// executable, loaded on first use, so that a solve that needs neither loads neither library's
// chain (SuiteSparse with OpenBLAS; hypre with MPI).
#pragma once
#include <Eigen/SparseCore>
#include <string>

namespace fibnet {

// What a plugin is handed: a symmetric matrix's lower triangle (the Hessian's, rve.hpp).
using SparseMatrix = Eigen::SparseMatrix<double>;

// The entry point `symbol` of the plugin `library` ("libfibnet_cholmod.so"), loaded from the
// executable's directory (once; later calls find it loaded); nullptr if it cannot be loaded or
// has no such symbol, with *why naming the library and dlopen's reason. It throws nothing: its
// callers load under std::call_once, which libstdc++ runs under pthread_once, and an exception
// unwinding through that aborts the process; they throw after, with *why.
void* plugin_entry(const std::string& library, const char* symbol, std::string* why);

}  // namespace fibnet
