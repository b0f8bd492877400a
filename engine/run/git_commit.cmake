# Writes the git commit of SOURCE_DIR into OUTPUT, a header defining
# JUMPSWEEP_GIT_COMMIT. Run at build time (cmake -P) by the js_git_commit
# target, so every build stamps the commit checked out then, not the one
# CMake was configured at. The header is rewritten only when the commit
# changes: a build at the same commit recompiles nothing. Without git, or
# outside a git checkout, the commit is "unknown".
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY "${SOURCE_DIR}"
                RESULT_VARIABLE _rc OUTPUT_VARIABLE _commit
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT _rc EQUAL 0 OR NOT _commit)
  set(_commit "unknown")
endif()
file(WRITE "${OUTPUT}.tmp"
     "// Generated at build time by engine/run/git_commit.cmake. Do not edit.\n"
     "#pragma once\n"
     "#define JUMPSWEEP_GIT_COMMIT \"${_commit}\"\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUTPUT}.tmp" "${OUTPUT}")
file(REMOVE "${OUTPUT}.tmp")
