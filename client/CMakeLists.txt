# gitstar_client: the C++ client library; gitstar: the CLI; python/: an example client whose stubs are generated
# at build time.
find_package(gRPC CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(gitstar_client STATIC src/Client.cpp src/ConnectionOptions.cpp)
target_include_directories(gitstar_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gitstar_client PUBLIC gitstar_proto gRPC::grpc++)
gitstar_target_defaults(gitstar_client)

# The RGP trainer's remote evaluator (gitstar-train --servers): it needs gRPC, so it lives here and not in
# gitstar::planner; gitstar-train links it when the service is built.
add_library(gitstar_rgp_remote STATIC src/RemoteEvaluator.cpp)
target_include_directories(gitstar_rgp_remote PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gitstar_rgp_remote PUBLIC gitstar_client gitstar::planner)
gitstar_target_defaults(gitstar_rgp_remote)
if(TARGET gitstar-train)
  # With the CLI's transport-security flags (--tls-ca, --token-file, ...), for a fleet that requires them.
  target_sources(gitstar-train PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/apps/ConnectionFlags.cpp)
  target_include_directories(gitstar-train PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/apps)
  target_link_libraries(gitstar-train PRIVATE gitstar_rgp_remote)
  target_compile_definitions(gitstar-train PRIVATE GITSTAR_HAVE_REMOTE_EVALUATION=1)
endif()

add_executable(gitstar apps/gitstar_cli.cpp apps/ConnectionFlags.cpp apps/LinearMotionFlag.cpp)
target_link_libraries(gitstar PRIVATE gitstar_client CLI11::CLI11 nlohmann_json::nlohmann_json)
# dds-echo shares server/dds's subscriber when that library is built (server/ is configured before client/).
if(TARGET gitstar_dds)
  target_sources(gitstar PRIVATE apps/DdsEchoCommand.cpp)
  target_link_libraries(gitstar PRIVATE gitstar_dds)
else()
  target_sources(gitstar PRIVATE apps/DdsEchoCommandUnavailable.cpp)
endif()
gitstar_target_defaults(gitstar)
install(TARGETS gitstar RUNTIME DESTINATION bin)

# Python stubs: protoc's Python messages plus Debian's grpc_python_plugin (python3-grpc-tools is too old).
find_program(GITSTAR_GRPC_PYTHON_PLUGIN grpc_python_plugin)
if(GITSTAR_GRPC_PYTHON_PLUGIN)
  set(_py_out ${CMAKE_BINARY_DIR}/python)
  set(_py_generated "")
  set(_py_inputs "")
  # grpc.health.v1 is left out: a directory named grpc/ would be shadowed by python3-grpcio's package.
  set(_py_protos ${GITSTAR_PROTO_RELATIVE_FILES})
  list(FILTER _py_protos EXCLUDE REGEX "^grpc/")
  foreach(_proto IN LISTS _py_protos)
    string(REGEX REPLACE "\\.proto$" "" _stem ${_proto})
    list(APPEND _py_generated ${_py_out}/${_stem}_pb2.py ${_py_out}/${_stem}_pb2_grpc.py)
    list(APPEND _py_inputs ${GITSTAR_PROTO_SOURCE_DIR}/${_proto})
  endforeach()
  add_custom_command(
    OUTPUT ${_py_generated}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_py_out}
    COMMAND protobuf::protoc --proto_path=${GITSTAR_PROTO_SOURCE_DIR} --python_out=${_py_out}
            --grpc_python_out=${_py_out} --plugin=protoc-gen-grpc_python=${GITSTAR_GRPC_PYTHON_PLUGIN}
            ${_py_protos}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/python/gitstar_client.py ${_py_out}/
    DEPENDS ${_py_inputs} ${CMAKE_CURRENT_SOURCE_DIR}/python/gitstar_client.py
    WORKING_DIRECTORY ${GITSTAR_PROTO_SOURCE_DIR}
    COMMENT "protoc: Python messages and gRPC stubs into ${_py_out}"
    VERBATIM)
  add_custom_target(gitstar_python_client ALL DEPENDS ${_py_generated})
endif()
