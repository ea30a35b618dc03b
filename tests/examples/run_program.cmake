# What the examples' claim tests share (included by tests/examples/*_test.cmake).
#
# run_program(<program> <result> <output> <error> [args...]): runs <program> with the args
# (60 s at most) and sets <result> to its exit status (or an error string), <output> and
# <error> to what it printed on stdout and stderr.
function(run_program program result output error)
  execute_process(COMMAND "${program}" ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  set(${result} "${rc}" PARENT_SCOPE)
  set(${output} "${out}" PARENT_SCOPE)
  set(${error} "${err}" PARENT_SCOPE)
endfunction()
