# Run at every build (cmake -P): writes OUT, a header with the commit the
# sources are at and whether tracked files differ from it, and rewrites it only
# when that changes, so that a build that changes nothing recompiles nothing.
# Outside a git checkout (a source tarball) the commit is "unknown".
execute_process(COMMAND git -C "${SOURCE_DIR}" rev-parse HEAD
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE no_git ERROR_QUIET)
set(dirty false)
if(no_git)
  set(commit unknown)
else()
  execute_process(COMMAND git -C "${SOURCE_DIR}" status --porcelain
                          --untracked-files=no
                  OUTPUT_VARIABLE changes ERROR_QUIET)
  if(NOT changes STREQUAL "")
    set(dirty true)
  endif()
endif()
set(text "// Generated at build time by cmake/WriteBuildCommit.cmake.\n#define REMPS_BUILD_COMMIT \"${commit}\"\n#define REMPS_BUILD_DIRTY ${dirty}\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
