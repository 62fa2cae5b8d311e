# Finds the dependencies of gitstar::planner. Included by our build and by the installed
# gitstarConfig.cmake, so that outside projects see exactly the same targets.
include(CMakeFindDependencyMacro)

find_dependency(Threads)
find_dependency(Eigen3 3.3 NO_MODULE)
find_dependency(fcl)
find_dependency(Boost COMPONENTS serialization filesystem system)
find_dependency(ompl)

# OMPL 1.5.2 exports variables, not targets, and its include list contains /usr/include itself,
# which must not be passed as -isystem. Wrap the library in an imported target instead.
if(NOT TARGET gitstar::ompl)
  add_library(gitstar::ompl INTERFACE IMPORTED)
  set_target_properties(gitstar::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES};Eigen3::Eigen;Boost::serialization;Boost::filesystem;Boost::system")
endif()
