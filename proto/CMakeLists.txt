# gitstar_proto: C++ messages and gRPC stubs for gitstar.v1 and our client copy of grpc.health.v1.
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)

set(GITSTAR_PROTO_FILES
    gitstar/v1/scene.proto
    gitstar/v1/planning.proto
    gitstar/v1/evaluation.proto
    gitstar/v1/service.proto
    grpc/health/v1/health.proto)
set(GITSTAR_PROTO_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "Root of the .proto files")
set(GITSTAR_PROTO_RELATIVE_FILES ${GITSTAR_PROTO_FILES} CACHE INTERNAL "The .proto files, relative to their root")

set(_out ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${_out})
set(_sources "")
set(_absolute "")
foreach(_proto IN LISTS GITSTAR_PROTO_FILES)
  string(REGEX REPLACE "\\.proto$" "" _stem ${_proto})
  set(_generated ${_out}/${_stem}.pb.cc ${_out}/${_stem}.pb.h ${_out}/${_stem}.grpc.pb.cc ${_out}/${_stem}.grpc.pb.h)
  list(APPEND _sources ${_generated})
  list(APPEND _absolute ${CMAKE_CURRENT_SOURCE_DIR}/${_proto})
endforeach()

add_custom_command(
  OUTPUT ${_sources}
  COMMAND protobuf::protoc --proto_path=${CMAKE_CURRENT_SOURCE_DIR} --cpp_out=${_out} --grpc_out=${_out}
          --plugin=protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin> ${GITSTAR_PROTO_FILES}
  DEPENDS ${_absolute} protobuf::protoc gRPC::grpc_cpp_plugin
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "protoc: gitstar.v1 C++ messages and gRPC stubs"
  VERBATIM)

add_library(gitstar_proto STATIC ${_sources})
target_include_directories(gitstar_proto SYSTEM PUBLIC ${_out})
target_link_libraries(gitstar_proto PUBLIC protobuf::libprotobuf gRPC::grpc++ gRPC::grpc++_reflection)
