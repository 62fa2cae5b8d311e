# gitstar-server: the gRPC planning service. Everything but main.cpp is the library gitstar_server_core, which
# the unit tests link; server/dds/ (helper-owned) adds the DDS mirror when present.
find_package(gRPC CONFIG REQUIRED)
find_package(prometheus-cpp CONFIG REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(octomap REQUIRED)
# URDF robots in requests: the XML is checked for file references before the planner library parses it.
find_library(GITSTAR_TINYXML_LIBRARY tinyxml REQUIRED)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dds/CMakeLists.txt)
  add_subdirectory(dds)
endif()

file(GLOB GITSTAR_SERVER_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM GITSTAR_SERVER_CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)

add_library(gitstar_server_core STATIC ${GITSTAR_SERVER_CORE_SOURCES})
target_include_directories(gitstar_server_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(gitstar_server_core SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(gitstar_server_core
  PUBLIC gitstar::planner gitstar_proto prometheus-cpp::core spdlog::spdlog
  PRIVATE OpenSSL::Crypto ${OCTOMAP_LIBRARIES} ${GITSTAR_TINYXML_LIBRARY})
gitstar_target_defaults(gitstar_server_core)
if(TARGET gitstar_dds)
  target_link_libraries(gitstar_server_core PUBLIC gitstar_dds)
  target_compile_definitions(gitstar_server_core PUBLIC GITSTAR_HAVE_DDS=1)
endif()

add_executable(gitstar-server src/main.cpp)
target_link_libraries(gitstar-server PRIVATE gitstar_server_core prometheus-cpp::pull CLI11::CLI11)
gitstar_target_defaults(gitstar-server)
install(TARGETS gitstar-server RUNTIME DESTINATION bin)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/load/gitstar_load.cpp)
  add_executable(gitstar-load load/gitstar_load.cpp)
  target_link_libraries(gitstar-load PRIVATE gitstar_client gitstar_server_core CLI11::CLI11)
  gitstar_target_defaults(gitstar-load)
  install(TARGETS gitstar-load RUNTIME DESTINATION bin)
endif()

# DDS measurements through the server; only with the mirror.
if(TARGET gitstar_dds AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/load/gitstar_load_dds.cpp)
  add_executable(gitstar-load-dds load/gitstar_load_dds.cpp)
  target_link_libraries(gitstar-load-dds PRIVATE gitstar_client gitstar_dds CLI11::CLI11)
  gitstar_target_defaults(gitstar-load-dds)
endif()
