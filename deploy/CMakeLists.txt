# deploy: no C++ here; the tests of the deployment files (docs/deploy.md describes the files).
if(NOT GITSTAR_BUILD_TESTS)
  return()
endif()

# This directory is added before the top level enables testing, and add_test() is ignored without it.
enable_testing()

option(GITSTAR_CONTAINER_TESTS
       "Register the container smoke test (label container; installs podman and friends, builds the image)" ON)

find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  # Renders every kustomize overlay and checks the manifests against the server's real flags and metrics.
  set(_structure_command ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/integration/deploy_k8s_structure.py
                         --self-test)
  if(TARGET gitstar-server)
    list(APPEND _structure_command --server-binary $<TARGET_FILE:gitstar-server>)
  endif()
  if(TARGET gitstar-train)
    list(APPEND _structure_command --train-binary $<TARGET_FILE:gitstar-train>)
  endif()
  add_test(NAME deploy_k8s_structure COMMAND ${_structure_command})
  set_tests_properties(deploy_k8s_structure PROPERTIES LABELS integration TIMEOUT 120 SKIP_RETURN_CODE 77)
endif()

find_program(GITSTAR_PROMTOOL promtool)
if(GITSTAR_PROMTOOL)
  add_test(NAME deploy_prometheus_config
           COMMAND ${GITSTAR_PROMTOOL} check config ${CMAKE_CURRENT_SOURCE_DIR}/prometheus/prometheus.yml)
  set_tests_properties(deploy_prometheus_config PROPERTIES LABELS integration TIMEOUT 60)
endif()

# The certificates the transport-security tests use: a CA, a server and a client certificate that verify.
add_test(NAME deploy_tls_test_certs
         COMMAND ${CMAKE_COMMAND} -E env bash ${CMAKE_CURRENT_SOURCE_DIR}/tls/make-test-certs.sh
                 --verify ${CMAKE_CURRENT_BINARY_DIR}/tls-test-certs)
set_tests_properties(deploy_tls_test_certs PROPERTIES LABELS integration TIMEOUT 120)

if(GITSTAR_CONTAINER_TESTS AND TARGET gitstar-server AND TARGET gitstar)
  add_test(NAME deploy_container_smoke
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/smoke-test.sh --bin-dir $<TARGET_FILE_DIR:gitstar-server>
                   --artifact-dir ${CMAKE_BINARY_DIR})
  # One test at a time uses podman's store; it needs the network for apt inside the image build.
  set_tests_properties(deploy_container_smoke PROPERTIES LABELS container TIMEOUT 900 RUN_SERIAL TRUE)
endif()
