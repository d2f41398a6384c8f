# End-to-end check of `phormica design` on a tiny mission (4 robots, 3 s): the output folder is
# complete, the same seed gives the same designed blob and elites with 1 and 2 threads and under
# mpirun with 2 ranks, and bad input exits with status 2 and a message naming the problem.
# Arguments: -DPHORMICA=path -DMISSION=file -DOUT=dir [-DMPIEXEC=mpirun] [-DDOT=dot]
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

include(${CMAKE_CURRENT_LIST_DIR}/../../../cmake/cli_checks.cmake)

set(common -m ${MISSION} -b 1200 -s 3 -q)
cli_run(threads-1 ${PHORMICA} design ${common} -j 1 -o ${OUT}/t1)
cli_run(threads-2 ${PHORMICA} design ${common} -j 2 -o ${OUT}/t2)
set(runs t1 t2)
if(MPIEXEC)
  cli_run_mpi(mpi-2 2 ${PHORMICA} design --mpi ${common} -j 1 -o ${OUT}/m2)
  list(APPEND runs m2)
endif()

set(expected best.blob best.txt best-run.png elites.tsv report.md elites/iteration-01.blob)
if(DOT)
  list(APPEND expected best.dot best.png)
endif()
foreach(f ${expected})
  if(NOT EXISTS ${OUT}/t1/${f})
    message(FATAL_ERROR "phormica design wrote no ${f}")
  endif()
endforeach()
file(READ ${OUT}/t1/report.md report)
foreach(needle "## Best controller" "## Iterations" "| design seed | 3 |" "seeds not used")
  string(FIND "${report}" "${needle}" at)
  if(at LESS 0)
    message(FATAL_ERROR "report.md lacks '${needle}':\n${report}")
  endif()
endforeach()
execute_process(COMMAND ${PHORMICA} show ${OUT}/t1/best.blob RESULT_VARIABLE rc OUTPUT_VARIABLE shown)
if(NOT rc EQUAL 0 OR NOT shown MATCHES "PFSM")
  message(FATAL_ERROR "phormica show cannot read the designed blob (${rc}): ${shown}")
endif()

foreach(r ${runs})
  foreach(f best.blob elites.tsv)
    file(SHA256 ${OUT}/t1/${f} reference)
    file(SHA256 ${OUT}/${r}/${f} hash)
    if(NOT hash STREQUAL reference)
      message(FATAL_ERROR "${r}/${f} differs from t1/${f}: the design seed did not reproduce")
    endif()
  endforeach()
endforeach()

# Bad input: status 2 and a message naming what was wrong.
cli_refused(2 "needs at least 1008" ${PHORMICA} design -m ${MISSION} -b 100 -o ${OUT}/small)
cli_refused(2 "no built-in mission" ${PHORMICA} design -m no_such_mission -o ${OUT}/none)
cli_refused(2 "--test-runs" ${PHORMICA} design -m ${MISSION} --test-runs -1 -o ${OUT}/neg)
message(STATUS "phormica design: outputs complete, ${runs} identical, bad input refused")
