# cmake -DSOURCE_DIR=... -DOUTPUT=... -P git_revision.cmake: writes OUTPUT, a header defining RUMMAGE_GIT_REVISION
# (the checkout's HEAD, "unknown" outside git), at every build, but touches it only when the revision changed, so
# only what includes it recompiles, and only then.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY "${SOURCE_DIR}"
                OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
if(failed OR NOT revision)
  set(revision "unknown")
endif()
set(text "// Written at build time by cmake/git_revision.cmake.\n#pragma once\n#define RUMMAGE_GIT_REVISION \"${revision}\"\n")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUTPUT}" "${text}")
endif()
