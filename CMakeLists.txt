cmake_minimum_required(VERSION 3.18)
project(fibnet VERSION 1.0.0 LANGUAGES CXX)

# The reference implementation of Lake, Hadi, Lai & Barocas (2012): a Voronoi collagen network in
# parallel with a neo-Hookean matrix. A small library in layers (src/<layer>/) and one thin tool
# per step (src/app/tools/).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Built into build/stage; the Makefile installs each tool into build/bin only when its bytes
# change, so that a comment edited in the library reruns no solve.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/stage)

# make fuzz: every target, the library (its readers) first of all, is built with AddressSanitizer
# and libFuzzer's coverage instrumentation; the fuzz targets add libFuzzer's main (tests/).
option(FIBNET_FUZZ "build the libFuzzer targets (clang; make fuzz)" OFF)
if(FIBNET_FUZZ)
  add_compile_options(-fsanitize=address,fuzzer-no-link -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address)
endif()

# Each tool is a short process, run hundreds of times by make all (a ~700-fibre solve takes
# ~10 ms), so its start-up counts: the dynamic linker resolving shared libraries took several
# milliseconds of each process (make bench, section 1b). The libraries the library itself uses
# (Qhull, GSL, Boost.ProgramOptions, nettle) are linked from their static archives, which
# Debian's -dev packages ship, and the tools link libstdc++ statically as well. CHOLMOD stays a
# plugin (below).
option(FIBNET_STATIC_LIBS "link Qhull, GSL, Boost.ProgramOptions and nettle statically, and libstdc++ into the tools" ON)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Qhull REQUIRED)
find_package(GSL REQUIRED)
if(FIBNET_STATIC_LIBS)
  set(Boost_USE_STATIC_LIBS ON)
endif()
find_package(Boost 1.70 REQUIRED COMPONENTS program_options)
# CHOLMOD (SuiteSparse) has no CMake package on Debian 12: its header and library directly.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
# hypre (BoomerAMG) for the AMG preconditioner's plugin, and the MPI it is built on.
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY HYPRE REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
# nettle: SHA-256 of every input, recorded in every output (src/io/provenance.cpp).
find_path(NETTLE_INCLUDE_DIR nettle/sha2.h REQUIRED)
if(FIBNET_STATIC_LIBS)
  find_library(NETTLE_STATIC_LIBRARY NAMES libnettle.a REQUIRED)
  find_library(GSL_STATIC_LIBRARY NAMES libgsl.a REQUIRED)
  find_library(GSLCBLAS_STATIC_LIBRARY NAMES libgslcblas.a REQUIRED)
  set(FIBNET_NETTLE ${NETTLE_STATIC_LIBRARY})
  set(FIBNET_QHULL Qhull::qhullstatic_r)
  set(FIBNET_GSL ${GSL_STATIC_LIBRARY} ${GSLCBLAS_STATIC_LIBRARY} m)
else()
  find_library(NETTLE_LIBRARY nettle REQUIRED)
  set(FIBNET_NETTLE ${NETTLE_LIBRARY})
  set(FIBNET_QHULL Qhull::qhull_r)
  set(FIBNET_GSL GSL::gsl)
endif()

# The library in layers, a target each (src/<layer>/), each linking only the layers below it:
#   core      errors, the spelling of numbers
#   model     units and parameters, the fibre and matrix laws, the network, the RVE problem, stress
#   geometry  seed points, the Voronoi tessellation (Qhull), prestretch, clip and prune  } each on
#   solver    the factorisations (Eigen; CHOLMOD as a plugin), conjugate gradients with a } model,
#             kept factor, Newton's method and its certificate                          } beside
#   io        the text formats, tables, solutions, states, provenance                   } the others
#   analysis  statistics, the reports, the claims and the studies' tables (on io)
#   app       the command line (parameters as options, the files of a run, the libraries'
#             versions), on all of them; src/app/tools/ the tools
# A layer's headers are on the include path of that layer and those above it only, so a file that
# includes a higher layer's header does not build (tests/CMakeLists.txt checks that it does not).
function(fibnet_layer name)
  cmake_parse_arguments(L "" "BATCH" "SOURCES;LINK" ${ARGN})
  add_library(fibnet_${name} STATIC ${L_SOURCES})
  target_include_directories(fibnet_${name} PUBLIC src/${name})
  target_compile_options(fibnet_${name} PRIVATE -Wall -Wextra)
  target_link_libraries(fibnet_${name} PUBLIC ${L_LINK})
  # A layer compiles as a few translation units (a unity build, BATCH sources each, 8 unless
  # given): its sources share the headers (Eigen, Boost, the standard library), which were most
  # of each file's compile time, parsed once per unit (make bench, section 2; the build).
  if(NOT L_BATCH)
    set(L_BATCH 8)
  endif()
  set_target_properties(fibnet_${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${L_BATCH})
endfunction()
fibnet_layer(core SOURCES src/core/format.cpp)
target_compile_definitions(fibnet_core PUBLIC FIBNET_VERSION="${PROJECT_VERSION}")
fibnet_layer(model LINK fibnet_core Eigen3::Eigen ${FIBNET_GSL} SOURCES
  src/model/units.cpp src/model/parameters.cpp src/model/fibre_law.cpp src/model/matrix_law.cpp src/model/network.cpp
  src/model/rve.cpp src/model/stress.cpp)
target_include_directories(fibnet_model SYSTEM PUBLIC ${GSL_INCLUDE_DIRS})
# (Boost.Graph is header-only; it comes with Boost's headers)
fibnet_layer(geometry LINK fibnet_model ${FIBNET_QHULL} Boost::headers SOURCES
  src/geometry/seeds.cpp src/geometry/voronoi.cpp src/geometry/clip.cpp src/geometry/cell.cpp)
# (newton.cpp alone is the longest unit: the solver's sources compile side by side)
fibnet_layer(solver BATCH 1 LINK fibnet_model ${CMAKE_DL_LIBS} SOURCES src/solver/plugin.cpp src/solver/options.cpp src/solver/factorisation.cpp src/solver/krylov.cpp
  src/solver/cores.cpp src/solver/preconditioner.cpp src/solver/trust_region.cpp src/solver/newton.cpp)
target_include_directories(fibnet_solver PRIVATE ${CHOLMOD_INCLUDE_DIR})
fibnet_layer(io LINK fibnet_model ${FIBNET_NETTLE} SOURCES
  src/io/textio.cpp src/io/table.cpp src/io/solution.cpp src/io/state.cpp src/io/network_io.cpp src/io/points.cpp
  src/io/config.cpp src/io/run_key.cpp src/io/values.cpp src/io/provenance.cpp src/io/vtk.cpp)
target_include_directories(fibnet_io PRIVATE ${NETTLE_INCLUDE_DIR})
fibnet_layer(analysis BATCH 7 LINK fibnet_io ${FIBNET_GSL} SOURCES
  src/analysis/stats.cpp src/analysis/design.cpp src/analysis/markdown.cpp src/analysis/paper_tables.cpp src/analysis/bootstrap.cpp src/analysis/claims.cpp
  src/analysis/sensitivity.cpp src/analysis/strain_path.cpp src/analysis/minima.cpp src/analysis/calibration.cpp
  src/analysis/rve_size.cpp src/analysis/boundaries.cpp src/analysis/stability.cpp src/analysis/performance.cpp src/analysis/verify.cpp)
# The reports run for milliseconds, and -O1 shortens the layer's compile, the build's longest, the
# most (measured by hand; their numbers are the same at every level: no -ffast-math, SSE2).
target_compile_options(fibnet_analysis PRIVATE -O1)
# The command line and the tools include Boost.ProgramOptions and Eigen, whose parsing was most of
# a 50-line tool's compile time: those headers are precompiled once (GCC) and reused by each.
add_library(fibnet_pch OBJECT src/app/pch.cpp)
target_link_libraries(fibnet_pch PRIVATE Eigen3::Eigen Boost::headers)
target_compile_definitions(fibnet_pch PRIVATE FIBNET_VERSION="${PROJECT_VERSION}" BOOST_ALL_NO_LIB)
target_compile_options(fibnet_pch PRIVATE -Wall -Wextra)
target_precompile_headers(fibnet_pch PRIVATE <algorithm> <cmath> <functional> <map> <memory> <set> <string> <vector>
  <Eigen/Core> <Eigen/SparseCore> <boost/program_options.hpp>)
fibnet_layer(app LINK fibnet_analysis fibnet_geometry fibnet_solver Boost::program_options SOURCES src/app/cli.cpp)
target_precompile_headers(fibnet_app REUSE_FROM fibnet_pch)
target_compile_definitions(fibnet_app PRIVATE BOOST_ALL_NO_LIB)
# Everything, for the tests.
add_library(fibnet INTERFACE)
target_link_libraries(fibnet INTERFACE fibnet_app)
# CHOLMOD as a plugin beside the tools, loaded only for a large system (src/solver/cholmod_backend.hpp):
# a small solve does not load SuiteSparse's chain, and its OpenMP thread limit is set first.
add_library(fibnet_cholmod MODULE src/solver/cholmod_backend.cpp)
set_target_properties(fibnet_cholmod PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
target_include_directories(fibnet_cholmod PRIVATE src/solver ${CHOLMOD_INCLUDE_DIR})
target_compile_options(fibnet_cholmod PRIVATE -Wall -Wextra)
target_link_libraries(fibnet_cholmod PRIVATE Eigen3::Eigen ${CHOLMOD_LIBRARY})
add_dependencies(fibnet_solver fibnet_cholmod)
# BoomerAMG as a plugin too (src/solver/hypre_backend.hpp): only a solve with --preconditioner amg
# loads hypre and MPI.
add_library(fibnet_hypre MODULE src/solver/hypre_backend.cpp)
set_target_properties(fibnet_hypre PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
target_include_directories(fibnet_hypre PRIVATE src/solver ${HYPRE_INCLUDE_DIR})
target_compile_options(fibnet_hypre PRIVATE -Wall -Wextra)
target_link_libraries(fibnet_hypre PRIVATE Eigen3::Eigen ${HYPRE_LIBRARY} MPI::MPI_CXX)
add_dependencies(fibnet_solver fibnet_hypre)

# The build record beside the tools: what the sources were (git describe), at every build.
add_custom_target(build_record ALL
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/fibnet-build.txt
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/build-record.cmake
  BYPRODUCTS ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/fibnet-build.txt
  COMMENT "build record (git describe)" VERBATIM)

foreach(tool fn-generate fn-prestretch fn-solve fn-summarize fn-stats fn-report)
  add_executable(${tool} src/app/tools/${tool}.cpp)
  target_compile_options(${tool} PRIVATE -Wall -Wextra)
  target_link_libraries(${tool} PRIVATE fibnet_app)
  target_precompile_headers(${tool} REUSE_FROM fibnet_pch)
  target_compile_definitions(${tool} PRIVATE BOOST_ALL_NO_LIB)
  if(FIBNET_STATIC_LIBS AND NOT FIBNET_FUZZ)  # (AddressSanitizer wants the shared libstdc++)
    target_link_options(${tool} PRIVATE -static-libstdc++ -static-libgcc)
  endif()
endforeach()


include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
