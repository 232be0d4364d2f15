find_package(GTest REQUIRED)
include(GoogleTest)
foreach(t fibre_law matrix_law voronoi clip cell rve periodic factorisation krylov preconditioner trust_region mechanics newton network_io textio run_key cli stats report claims fuzz_corpus)
  add_executable(test_${t} test_${t}.cpp)
  target_compile_options(test_${t} PRIVATE -Wall -Wextra)
  target_link_libraries(test_${t} PRIVATE fibnet GTest::gtest_main)
  target_compile_definitions(test_${t} PRIVATE FIBNET_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  gtest_discover_tests(test_${t} DISCOVERY_TIMEOUT 60)
endforeach()

# The layers (CMakeLists.txt): a file of a layer builds with a header of its own layer or a lower
# one, and does not with a higher layer's header (layers/check.sh). Each case is a target outside
# the default build, built by the test (the cases that must build in one build command, those that
# must not in another that keeps going past their failures).
# Each layer: a header below it builds, and one of each layer beside or above it is refused (geometry,
# solver and io stand side by side on model). check.sh refuses a case whose header exists nowhere.
set(FIBNET_LAYER_CHECKS
  model:format.hpp:ok model:seeds.hpp:refused model:newton.hpp:refused model:textio.hpp:refused model:cli.hpp:refused
  geometry:rve.hpp:ok geometry:newton.hpp:refused geometry:textio.hpp:refused geometry:claims.hpp:refused
  solver:rve.hpp:ok solver:voronoi.hpp:refused solver:table.hpp:refused solver:claims.hpp:refused
  io:network.hpp:ok io:newton.hpp:refused io:seeds.hpp:refused io:claims.hpp:refused
  analysis:table.hpp:ok analysis:newton.hpp:refused analysis:voronoi.hpp:refused analysis:cli.hpp:refused
  app:newton.hpp:ok app:voronoi.hpp:ok app:claims.hpp:ok)
foreach(item ${FIBNET_LAYER_CHECKS})
  string(REPLACE ":" ";" check ${item})
  list(GET check 0 LAYER)
  list(GET check 1 HEADER)
  string(REPLACE "." "_" name "layer_${LAYER}_${HEADER}")
  configure_file(layers/includes.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp @ONLY)
  add_library(${name} OBJECT EXCLUDE_FROM_ALL ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
  target_link_libraries(${name} PRIVATE fibnet_${LAYER})
endforeach()
add_test(NAME layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers/check.sh ${CMAKE_BINARY_DIR} ${FIBNET_LAYER_CHECKS})
# (it builds in the build tree, as incremental.sh does: not beside it; beside the other tests, which
# only run the tools, it may)
set_tests_properties(layers PROPERTIES RESOURCE_LOCK build_tree)

# Pipeline checks: the tools as a user runs them.
foreach(t bad_input guards hostile determinism threads mpi vtk fields run_key)
  add_test(NAME pipeline.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/${t}.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
endforeach()
add_test(NAME pipeline.help COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/help.sh ${PROJECT_SOURCE_DIR})
add_test(NAME pipeline.progress COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/progress.sh ${PROJECT_SOURCE_DIR})
add_test(NAME pipeline.variant COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/variant.sh ${PROJECT_SOURCE_DIR})
add_test(NAME pipeline.edges COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/edges.sh ${PROJECT_SOURCE_DIR})
add_test(NAME pipeline.example COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/example.sh ${PROJECT_SOURCE_DIR})
add_test(NAME pipeline.verify COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/verify.sh ${PROJECT_SOURCE_DIR})
add_test(NAME pipeline.groups COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/groups.sh ${PROJECT_SOURCE_DIR})
add_test(NAME pipeline.warm_start COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/warm_start.sh ${PROJECT_SOURCE_DIR})
add_test(NAME pipeline.studies COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/studies.sh ${PROJECT_SOURCE_DIR})
add_test(NAME pipeline.periodic COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/periodic.sh ${PROJECT_SOURCE_DIR})
add_test(NAME pipeline.sweep_chain COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/sweep_chain.sh ${PROJECT_SOURCE_DIR})
add_test(NAME pipeline.reuse COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/reuse.sh ${PROJECT_SOURCE_DIR})
add_test(NAME pipeline.rebuild COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/rebuild.sh ${PROJECT_SOURCE_DIR})
# It touches a library source and rebuilds: alone, so that no other test's make builds at once.
add_test(NAME pipeline.incremental COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/incremental.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(pipeline.incremental PROPERTIES RUN_SERIAL TRUE RESOURCE_LOCK build_tree TIMEOUT 1200)
add_test(NAME pipeline.dispatch COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/dispatch.sh ${PROJECT_SOURCE_DIR})
add_test(NAME pipeline.stability COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/stability.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(pipeline.stability PROPERTIES TIMEOUT 1200)
add_test(NAME pipeline.reproduction COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/reproduction.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(pipeline.reproduction PROPERTIES TIMEOUT 1200)
# The longest first (CTest orders by COST where it has no times of an earlier run, as in a new
# build directory; else by those times): seconds measured on 2 cores. Started last, the longest
# would run alone at the end.
foreach(cost reproduction:10 studies:6 reuse:7 guards:5 verify:5 periodic:5 hostile:4 bad_input:3 stability:3 sweep_chain:2)
  string(REPLACE ":" ";" cost ${cost})
  list(GET cost 0 t)
  list(GET cost 1 seconds)
  set_tests_properties(pipeline.${t} PROPERTIES COST ${seconds})
endforeach()
set_tests_properties(layers PROPERTIES COST 6)
target_compile_definitions(test_fuzz_corpus PRIVATE FIBNET_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz")

# make fuzz: a libFuzzer target per reader (clang only; fuzz_readers.hpp), one per folder of
# tests/fuzz (test_fuzz_corpus checks that the folders are the readers).
if(FIBNET_FUZZ)
  file(GLOB fuzz_folders LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*)
  list(REMOVE_ITEM fuzz_folders README)
  foreach(reader ${fuzz_folders})
    add_executable(fuzz_${reader} fuzz_main.cpp)
    target_compile_definitions(fuzz_${reader} PRIVATE FIBNET_FUZZ_READER=${reader} FIBNET_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
    target_link_libraries(fuzz_${reader} PRIVATE fibnet)
    target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
