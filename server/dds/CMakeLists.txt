# gitstar_dds: the Cyclone DDS mirror of plan updates, plan status and ROS 2 joint trajectories, and the
# dds-echo subscriber (library function plus the stand-alone gitstar-dds-echo). It uses the planner library
# for time parameterisation and nothing of gRPC, so the server passes it plain C++ structs.
find_package(CycloneDDS 0.10 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)

# Every IDL file is compiled on its own (the generated headers include each other by path), with `final`
# extensibility so that writers use plain CDR, the only encoding ROS 2's rmw_cyclonedds_cpp speaks.
set(GITSTAR_DDS_IDL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/idl)
set(GITSTAR_DDS_IDL_FILES
    builtin_interfaces/msg/Time.idl
    builtin_interfaces/msg/Duration.idl
    std_msgs/msg/Header.idl
    trajectory_msgs/msg/JointTrajectoryPoint.idl
    trajectory_msgs/msg/JointTrajectory.idl
    gitstar/dds/PlanUpdate.idl
    gitstar/dds/PlanStatus.idl)
list(TRANSFORM GITSTAR_DDS_IDL_FILES PREPEND ${GITSTAR_DDS_IDL_DIR}/)
idlc_generate(TARGET gitstar_dds_types
              FILES ${GITSTAR_DDS_IDL_FILES}
              INCLUDES ${GITSTAR_DDS_IDL_DIR}
              BASE_DIR ${GITSTAR_DDS_IDL_DIR}
              DEFAULT_EXTENSIBILITY final)

add_library(gitstar_dds STATIC
  src/CommandLine.cpp
  src/DataAvailableListener.cpp
  src/DdsEcho.cpp
  src/DdsEchoUntilInterrupted.cpp
  src/DdsError.cpp
  src/DdsMirror.cpp
  src/Entity.cpp
  src/LoopbackConfig.cpp
  src/Participant.cpp
  src/Qos.cpp
  src/QosProfiles.cpp
  src/Reader.cpp
  src/SampleFormat.cpp
  src/SampleViews.cpp
  src/Topic.cpp
  src/UpdateRecord.cpp
  src/WaitSet.cpp
  src/Writer.cpp)
add_library(gitstar::dds ALIAS gitstar_dds)
# The generated C types are public so that tests and tools can read samples with the Reader wrapper.
target_include_directories(gitstar_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gitstar_dds PUBLIC CycloneDDS::ddsc gitstar::planner CLI11::CLI11
                                  PRIVATE gitstar_dds_types nlohmann_json::nlohmann_json)
gitstar_target_defaults(gitstar_dds)
# Generated code is not ours to keep warning-free.
get_target_property(_gitstar_dds_generated gitstar_dds_types INTERFACE_SOURCES)
set_source_files_properties(${_gitstar_dds_generated} PROPERTIES COMPILE_OPTIONS -w)

add_executable(gitstar-dds-echo apps/gitstar_dds_echo.cpp)
target_link_libraries(gitstar-dds-echo PRIVATE gitstar_dds)
gitstar_target_defaults(gitstar-dds-echo)
install(TARGETS gitstar-dds-echo RUNTIME DESTINATION bin)

# tests/ is configured after this directory, so hook our tests and benchmarks up once the whole project is
# known: DDS benchmarks need the library, and DDS integration tests run gitstar-dds-echo as their subscriber.
function(gitstar_dds_wire_tests)
  file(GLOB _dds_benches CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/microbench/dds_*.cpp)
  foreach(_source IN LISTS _dds_benches)
    get_filename_component(_name ${_source} NAME_WE)
    if(TARGET bench_${_name})
      target_link_libraries(bench_${_name} PRIVATE gitstar_dds)
      target_compile_definitions(bench_${_name} PRIVATE GITSTAR_BINARY_DIR="${CMAKE_BINARY_DIR}")
      add_dependencies(bench_${_name} gitstar-dds-echo)
    endif()
  endforeach()
  file(GLOB _dds_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/integration/dds_*.cpp
                                         ${PROJECT_SOURCE_DIR}/tests/unit/dds_*.cpp)
  foreach(_source IN LISTS _dds_tests)
    get_filename_component(_name ${_source} NAME_WE)
    if(TARGET test_${_name})
      add_dependencies(test_${_name} gitstar-dds-echo)
    endif()
  endforeach()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL gitstar_dds_wire_tests)
