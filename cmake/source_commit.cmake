# Writes OUTPUT, the definition of tribosph::io::source_commit(): the git commit of SOURCE_DIR
# (12 hex digits, "-dirty" when tracked files differ from it; "unknown" outside a git checkout
# or without git). Run at every build (the target tribosph_source_commit); the file is rewritten
# only when its text changes, so that an unchanged commit recompiles nothing.
set(commit "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" rev-parse --short=12 HEAD
                  OUTPUT_VARIABLE head OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                  RESULT_VARIABLE head_status)
  if(head_status EQUAL 0 AND NOT head STREQUAL "")
    set(commit "${head}")
    # (status, not diff-index: it compares the contents of files whose time alone changed)
    execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" status --porcelain
                            --untracked-files=no
                    OUTPUT_VARIABLE changes RESULT_VARIABLE status_result ERROR_QUIET)
    if(NOT status_result EQUAL 0 OR NOT changes STREQUAL "")
      string(APPEND commit "-dirty")
    endif()
  endif()
endif()
set(text "// Written by cmake/source_commit.cmake at build time: not to be edited.
#include \"io/source_commit.hpp\"

namespace tribosph::io {

const char* source_commit() { return \"${commit}\"; }

}  // namespace tribosph::io
")
set(old "")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUTPUT}" "${text}")
endif()
