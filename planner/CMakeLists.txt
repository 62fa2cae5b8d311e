# gitstar::planner: EIT*, GIT*, heuristics, problems, scenes, robots, benchmarking and RGP.
# It depends on OMPL, FCL and Eigen only; nothing here may use gRPC, DDS or Prometheus.
include(GitstarDependencies)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(octomap REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)

file(GLOB_RECURSE GITSTAR_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE GITSTAR_PLANNER_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/gitstar/*.h)

add_library(gitstar_planner SHARED ${GITSTAR_PLANNER_SOURCES} ${GITSTAR_PLANNER_HEADERS})
add_library(gitstar::planner ALIAS gitstar_planner)
set_target_properties(gitstar_planner PROPERTIES OUTPUT_NAME gitstar_planner EXPORT_NAME planner
                                                 VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(gitstar_planner PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:include>)
target_link_libraries(gitstar_planner
  PUBLIC gitstar::ompl fcl Eigen3::Eigen Threads::Threads
  PRIVATE yaml-cpp ${urdfdom_LIBRARIES} assimp::assimp ${OCTOMAP_LIBRARIES} OpenSSL::Crypto)
target_include_directories(gitstar_planner SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})
target_compile_definitions(gitstar_planner PUBLIC GITSTAR_VERSION="${PROJECT_VERSION}")
gitstar_target_defaults(gitstar_planner)

# Command-line tools built on the library.
foreach(tool bench train)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/apps/gitstar_${tool}.cpp)
    add_executable(gitstar-${tool} apps/gitstar_${tool}.cpp)
    target_link_libraries(gitstar-${tool} PRIVATE gitstar::planner)
    gitstar_target_defaults(gitstar-${tool})
    install(TARGETS gitstar-${tool} RUNTIME DESTINATION bin)
  endif()
endforeach()

# Install: headers, library and a CMake package so that `find_package(gitstar)` gives gitstar::planner.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS gitstar_planner EXPORT gitstarTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/gitstar DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/heuristics)
  install(DIRECTORY heuristics/ DESTINATION ${CMAKE_INSTALL_DATADIR}/gitstar/heuristics)
endif()
install(EXPORT gitstarTargets NAMESPACE gitstar:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gitstar)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/gitstarConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/gitstarConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gitstar)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gitstarConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gitstarConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/gitstarConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/GitstarDependencies.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gitstar)
