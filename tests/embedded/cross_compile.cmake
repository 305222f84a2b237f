# Runs one cross-compiler on the core check and prints the section sizes.
# Invoked by CTest with -DCOMPILER, -DSIZE, -DOUT and -DFLAGS (a ;-list).
execute_process(COMMAND ${COMPILER} ${FLAGS} -o ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${COMPILER} failed (${rc}):\n${out}${err}")
endif()
execute_process(COMMAND ${SIZE} ${OUT} OUTPUT_VARIABLE sizes)
message(STATUS "${sizes}")
