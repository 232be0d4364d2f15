find_package(GTest REQUIRED)
include(GoogleTest)
foreach(t fibre_law matrix_law voronoi clip rve mechanics network_io stats)
  add_executable(test_${t} test_${t}.cpp)
  target_link_libraries(test_${t} PRIVATE fibnet GTest::gtest_main)
  gtest_discover_tests(test_${t} DISCOVERY_TIMEOUT 60)
endforeach()

# Pipeline checks: the tools as a user runs them.
foreach(t bad_input determinism)
  add_test(NAME pipeline.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/${t}.sh ${CMAKE_BINARY_DIR}/bin)
endforeach()
add_test(NAME pipeline.reproduction COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/reproduction.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(pipeline.reproduction PROPERTIES TIMEOUT 1200)
