# `phormica compare` end to end on a tiny mission (4 robots, 3 s): the same comparison with 1 and
# 2 threads and under mpirun with 2 ranks writes the same results (every score, every designed
# controller), and bad input exits with status 2 naming the problem.
# Arguments: -DPHORMICA=path -DMISSION=file -DOUT=dir [-DMPIEXEC=mpirun]
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

include(${CMAKE_CURRENT_LIST_DIR}/../../../cmake/cli_checks.cmake)

set(common --missions ${MISSION} --methods habanero,evopheromone,random-walk --designs 2
    --budget 1008 --eval-seeds 2 --seed 5 -q)
cli_run(threads-1 ${PHORMICA} compare ${common} -j 1 -o ${OUT}/t1)
cli_run(threads-2 ${PHORMICA} compare ${common} -j 2 -o ${OUT}/t2)
set(runs t2)
if(MPIEXEC)
  cli_run_mpi(mpi-2 2 ${PHORMICA} compare --mpi ${common} -j 1 -o ${OUT}/m2)
  list(APPEND runs m2)
endif()

file(READ ${OUT}/t1/results.csv reference)
string(REGEX MATCHALL "\n" lines "${reference}")
list(LENGTH lines n)
# Header + 3 methods x 2 designs x 2 evaluation seeds.
if(NOT n EQUAL 13)
  message(FATAL_ERROR "results.csv has ${n} lines, expected 13:\n${reference}")
endif()
file(GLOB blobs RELATIVE ${OUT}/t1/controllers ${OUT}/t1/controllers/*.blob)
list(LENGTH blobs nblobs)
if(NOT nblobs EQUAL 6)
  message(FATAL_ERROR "expected 6 designed controllers, found ${nblobs}: ${blobs}")
endif()
foreach(r ${runs})
  file(READ ${OUT}/${r}/results.csv other)
  if(NOT other STREQUAL reference)
    message(FATAL_ERROR "${r}: results.csv differs from 1 thread:\n${other}\n--- vs ---\n${reference}")
  endif()
  foreach(b ${blobs})
    file(SHA256 ${OUT}/t1/controllers/${b} h1)
    file(SHA256 ${OUT}/${r}/controllers/${b} h2)
    if(NOT h1 STREQUAL h2)
      message(FATAL_ERROR "${r}: controllers/${b} differs from 1 thread")
    endif()
  endforeach()
endforeach()

cli_refused(2 "unknown method \"annealing\"" ${PHORMICA} compare --missions ${MISSION}
            --methods habanero,annealing -o ${OUT}/bad)
