# cmake -DCXX=... -DFLAGS=... -DINCLUDES=... -DSOURCE=... -DCASE=N -DOBJECT=... [-DEXPECT=regex]
#   -P expect_compile_error.cmake
# Compiles SOURCE with -DISMC_CASE=CASE. Without EXPECT it must compile. With EXPECT it must fail
# with exactly one error, the one EXPECT matches: a missing header or any other error fails the
# test instead of passing it (tests/compile_fail/designer_without_report.cpp).
set(args ${FLAGS} -std=c++17 -DISMC_CASE=${CASE})
list(REMOVE_DUPLICATES INCLUDES)
list(REMOVE_ITEM INCLUDES "")
foreach(dir ${INCLUDES})
  list(APPEND args -I${dir})
endforeach()
execute_process(COMMAND ${CXX} ${args} -c ${SOURCE} -o ${OBJECT}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE out)
file(REMOVE ${OBJECT})
if(NOT DEFINED EXPECT)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "case ${CASE} must compile and did not:\n${out}")
  endif()
  return()
endif()
if(code EQUAL 0)
  message(FATAL_ERROR "case ${CASE} compiled; expected an error matching '${EXPECT}':\n${out}")
endif()
string(REGEX MATCHALL "error:" errors "${out}")
list(LENGTH errors n)
if(NOT out MATCHES "${EXPECT}" OR NOT n EQUAL 1)
  message(FATAL_ERROR "case ${CASE} failed to compile with ${n} errors, not with the one "
                      "matching '${EXPECT}':\n${out}")
endif()
message(STATUS "case ${CASE} refused as expected:\n${out}")
