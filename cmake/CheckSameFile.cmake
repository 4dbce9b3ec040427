# cmake -P script: fails when COPY differs from ORIGINAL, the file it copies.
# When ORIGINAL does not exist (a checkout without the shared folder beside
# it) it prints "SKIPPED" and succeeds; CTest's SKIP_REGULAR_EXPRESSION turns
# that into a skipped test.
if(NOT EXISTS "${ORIGINAL}")
  message(STATUS "SKIPPED: ${ORIGINAL} does not exist, nothing to compare ${COPY} with")
  return()
endif()
if(NOT EXISTS "${COPY}")
  message(FATAL_ERROR "${COPY} is missing; copy ${ORIGINAL} there")
endif()
file(READ "${ORIGINAL}" original)
file(READ "${COPY}" copy)
if(NOT original STREQUAL copy)
  message(FATAL_ERROR "${COPY} differs from ${ORIGINAL}; copy it again (cp ${ORIGINAL} ${COPY})")
endif()
message(STATUS "${COPY} is identical to ${ORIGINAL}")
