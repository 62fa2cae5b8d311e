# Compile settings shared by every target of ours. Dependencies are included as SYSTEM so that
# their warnings do not drown ours.

if(GITSTAR_SANITIZE)
  string(REPLACE "," ";" _gitstar_sanitizers "${GITSTAR_SANITIZE}")
  set(GITSTAR_SANITIZE_FLAGS "")
  foreach(_san IN LISTS _gitstar_sanitizers)
    list(APPEND GITSTAR_SANITIZE_FLAGS "-fsanitize=${_san}")
  endforeach()
  list(APPEND GITSTAR_SANITIZE_FLAGS -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  message(STATUS "gitstar: sanitizers ${GITSTAR_SANITIZE_FLAGS}")
endif()

# gitstar_target_defaults(<target>): warnings as the project requires them, plus sanitizers.
function(gitstar_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(GITSTAR_SANITIZE_FLAGS)
    target_compile_options(${target} PRIVATE ${GITSTAR_SANITIZE_FLAGS})
    target_link_options(${target} PRIVATE ${GITSTAR_SANITIZE_FLAGS})
  endif()
endfunction()
