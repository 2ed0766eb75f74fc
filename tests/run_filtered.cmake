# Runs REEF_TEST_BINARY with --gtest_filter=REEF_TEST_FILTER, failing first when one of the
# filter's positive patterns selects no test: GoogleTest 1.12 exits 0 for an empty selection,
# so a renamed test would otherwise leave the entry green and empty.
string(FIND "${REEF_TEST_FILTER}" ":-" negative_at)
set(negative "")
set(positive "${REEF_TEST_FILTER}")
if(negative_at GREATER_EQUAL 0)
  string(SUBSTRING "${REEF_TEST_FILTER}" 0 ${negative_at} positive)
  string(SUBSTRING "${REEF_TEST_FILTER}" ${negative_at} -1 negative)
endif()
string(REPLACE ":" ";" patterns "${positive}")
foreach(pattern IN LISTS patterns)
  execute_process(COMMAND ${REEF_TEST_BINARY} --gtest_list_tests "--gtest_filter=${pattern}${negative}"
    OUTPUT_VARIABLE listed RESULT_VARIABLE code)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${REEF_TEST_BINARY} --gtest_list_tests failed (${code})")
  endif()
  # Test names are the indented lines of the listing.
  string(REGEX MATCHALL "\n  [^\n]+" names "\n${listed}")
  list(LENGTH names count)
  if(count EQUAL 0)
    message(FATAL_ERROR "--gtest_filter pattern '${pattern}${negative}' selects no test of ${REEF_TEST_BINARY}")
  endif()
  message(STATUS "'${pattern}${negative}' selects ${count} tests")
endforeach()
execute_process(COMMAND ${REEF_TEST_BINARY} "--gtest_filter=${REEF_TEST_FILTER}" RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "${REEF_TEST_BINARY} exited with ${code}")
endif()
