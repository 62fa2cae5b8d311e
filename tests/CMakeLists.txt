# Every tests/<label>/<name>.cpp becomes one GoogleTest executable test_<name>, discovered by ctest and
# labelled with its folder: unit, integration or slow. Google Benchmark files in microbench/ become
# build/bin/bench_<name>.
find_package(GTest REQUIRED)
include(GoogleTest)

set(GITSTAR_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

function(gitstar_add_test_folder label)
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}/*.cpp)
  foreach(_source IN LISTS _sources)
    get_filename_component(_name ${_source} NAME_WE)
    set(_target test_${_name})
    add_executable(${_target} ${_source})
    target_link_libraries(${_target} PRIVATE gitstar::planner GTest::gtest GTest::gmock GTest::gtest_main)
    # Service pieces, when built, are available to every test.
    foreach(_lib gitstar_client gitstar_rgp_remote gitstar_server_core gitstar_dds)
      if(GITSTAR_BUILD_SERVICE AND TARGET ${_lib})
        target_link_libraries(${_target} PRIVATE ${_lib})
      endif()
    endforeach()
    target_compile_definitions(${_target} PRIVATE
      GITSTAR_TEST_DATA_DIR="${GITSTAR_TEST_DATA_DIR}"
      GITSTAR_BINARY_DIR="${CMAKE_BINARY_DIR}"
      GITSTAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    set_target_properties(${_target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    gitstar_target_defaults(${_target})
    gtest_discover_tests(${_target} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()

gitstar_add_test_folder(unit)
gitstar_add_test_folder(integration)
gitstar_add_test_folder(slow)

if(GITSTAR_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/microbench/*.cpp)
  foreach(_source IN LISTS _benches)
    get_filename_component(_name ${_source} NAME_WE)
    add_executable(bench_${_name} ${_source})
    target_link_libraries(bench_${_name} PRIVATE gitstar::planner benchmark::benchmark benchmark::benchmark_main)
    foreach(_lib gitstar_client gitstar_server_core gitstar_dds)
      if(GITSTAR_BUILD_SERVICE AND TARGET ${_lib})
        target_link_libraries(bench_${_name} PRIVATE ${_lib})
      endif()
    endforeach()
    target_compile_definitions(bench_${_name} PRIVATE
      GITSTAR_TEST_DATA_DIR="${GITSTAR_TEST_DATA_DIR}"
      GITSTAR_BINARY_DIR="${CMAKE_BINARY_DIR}"
      GITSTAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gitstar_target_defaults(bench_${_name})
  endforeach()
endif()

# An outside OMPL project must find the installed package with find_package(gitstar CONFIG REQUIRED).
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_BINARY_DIR}/install-consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS integration TIMEOUT 600)
