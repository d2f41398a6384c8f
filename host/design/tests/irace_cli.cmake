# `phormica irace-export` end to end with the real irace 3.5 (Debian r-cran-irace):
#  1. the target runner prints the cost irace minimises, i.e. minus the score `phormica simulate`
#     prints for a maximised mission and the score itself for a minimised one, with or without
#     irace's optional bound argument; it forwards exactly its configuration to phormica, and a
#     bad configuration exits non-zero with a message naming the token;
#  2. the minimum budget irace-export enforces is the one irace itself demands;
#  3. irace tunes the exported directory (one iteration, the smallest budget irace accepts), and
#     best-controller turns its best configuration into a blob that decodes, equals the command
#     line irace printed, and scores on every seed exactly minus the cost irace recorded.
# Arguments: -DPHORMICA=path -DMISSION=tiny maximised mission file -DOUT=dir [-DRSCRIPT=path]
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

if(NOT RSCRIPT)
  message(STATUS "SKIPPED: Rscript not found; install r-base-core and r-cran-irace")
  return()
endif()
execute_process(COMMAND ${RSCRIPT} -e "library(irace); cat(as.character(packageVersion('irace')))"
                RESULT_VARIABLE rc OUTPUT_VARIABLE version ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(STATUS "SKIPPED: ${RSCRIPT} cannot load the R package irace (Debian r-cran-irace)")
  return()
endif()
message(STATUS "irace ${version}")

set(CLI_CHECK_DIR ${OUT})
include(${CMAKE_CURRENT_LIST_DIR}/../../../cmake/cli_checks.cmake)


# The score `phormica simulate` prints for one seed (second column of its table).
function(score_of mission seed config out_var)
  cli_run(simulate ${PHORMICA} simulate -m ${mission} -s ${seed} -j 1 -- ${config})
  if(NOT out MATCHES "\n${seed}\t([^\n]+)\n")
    message(FATAL_ERROR "no score for seed ${seed} in:\n${out}")
  endif()
  set(${out_var} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()

# -x as text, from x as `phormica simulate` prints it.
function(negated x out_var)
  if(x STREQUAL "0")
    set(${out_var} "0" PARENT_SCOPE)
  elseif(x MATCHES "^-(.*)")
    set(${out_var} "${CMAKE_MATCH_1}" PARENT_SCOPE)
  else()
    set(${out_var} "-${x}" PARENT_SCOPE)
  endif()
endfunction()

function(expect_equal what got expected)
  if(NOT got STREQUAL expected)
    message(FATAL_ERROR "${what}: got '${got}', expected '${expected}'")
  endif()
endfunction()

# ---- 1. the target runner's cost -----------------------------------------------------------
set(walk --nstates 2 --s0 0 --rwm0 10 --phe0 0 --n0 1 --n0x0 0 --c0x0 1 --p0x0 0.9 --s1 1 --phe1 1)
cli_run(export-max ${PHORMICA} irace-export ${OUT}/max -m ${MISSION} -b 54 --iterations 1 -s 1..5)
cli_run(export-min ${PHORMICA} irace-export ${OUT}/min -m aggregation -b 54 --iterations 1 -s 1..5)
foreach(seed 3 11)
  # tiny_decision maximises: cost = -score.
  score_of(${MISSION} ${seed} "${walk}" score)
  negated("${score}" expected)
  cli_run(runner-max ${OUT}/max/target-runner 7 2 424242 ${seed} ${walk})
  expect_equal("maximised mission, seed ${seed}: cost" "${out}" "${expected}\n")
  cli_run(runner-bound ${OUT}/max/target-runner 7 2 424242 ${seed} 12.5 ${walk})
  expect_equal("maximised mission with a bound, seed ${seed}: cost" "${out}" "${expected}\n")
  # aggregation minimises: cost = score (not a whole number, so every digit is compared).
  score_of(aggregation ${seed} "${walk}" score)
  cli_run(runner-min ${OUT}/min/target-runner 7 2 424242 ${seed} ${walk})
  expect_equal("minimised mission, seed ${seed}: cost" "${out}" "${score}\n")
endforeach()
if(NOT score MATCHES "\\.")
  message(FATAL_ERROR "aggregation's score ${score} is a whole number: pick another seed")
endif()
# PHORMICA overrides the executable; echo shows exactly what the runner passes on.
cli_run(override ${CMAKE_COMMAND} -E env PHORMICA=echo ${OUT}/max/target-runner 7 2 424242 3 ${walk})
expect_equal("forwarded command" "${out}"
             "simulate --mission ${OUT}/max/mission.json --seeds 3 --threads 1 --cost -- --nstates 2 --s0 0 --rwm0 10 --phe0 0 --n0 1 --n0x0 0 --c0x0 1 --p0x0 0.9 --s1 1 --phe1 1\n")
cli_refused(nonzero "--nstates" ${OUT}/max/target-runner 7 2 1 3 --nstates 9 --s0 0 --phe0 0)
cli_refused(nonzero "--p0x0" ${OUT}/max/target-runner 7 2 1 3 --nstates 2 --s0 1 --phe0 0
        --n0 1 --n0x0 0 --c0x0 4 --p0x0 0.905 --s1 1 --phe1 0)
cli_refused(nonzero "expected ID_CONFIGURATION" ${OUT}/max/target-runner 7 2 1 3)
cli_refused(nonzero "--cost: expected exactly one seed" ${PHORMICA} simulate -m ${MISSION} -s 1..2
        --cost -- ${walk})

# ---- 2. the minimum budget is irace's ------------------------------------------------------
cli_refused(nonzero "at least 1008 runs" ${PHORMICA} irace-export ${OUT}/x -m ${MISSION} -b 1007)
cli_refused(nonzero "at least 54 runs" ${PHORMICA} irace-export ${OUT}/x -m ${MISSION} -b 53
        --iterations 1)
cli_refused(nonzero "at least 5 instances" ${PHORMICA} irace-export ${OUT}/x -m ${MISSION} -s 1..4)
cli_refused(nonzero "seed 3 is given twice" ${PHORMICA} irace-export ${OUT}/x -m ${MISSION} -s 1..5,3)
cli_refused(nonzero "no_such_mission" ${PHORMICA} irace-export ${OUT}/x -m no_such_mission)
cli_run(export-1008 ${PHORMICA} irace-export ${OUT}/b1008 -m ${MISSION} -b 1008)
cli_refused(nonzero "at least '1008'" ${RSCRIPT} -e "irace::irace.cmdline()"
        --scenario ${OUT}/b1008/scenario.txt --max-experiments 1007)
cli_refused(nonzero "at least '54'" ${RSCRIPT} -e "irace::irace.cmdline()"
        --scenario ${OUT}/max/scenario.txt --max-experiments 53)

# ---- 3. a real irace run and its best configuration -----------------------------------------
# Seeds 101..140 differ from their positions in instances.txt, so the check below would catch
# an instance number passed where the seed belongs.
cli_run(export ${PHORMICA} irace-export ${OUT}/tune -m ${MISSION} -b 54 --iterations 1 -s 101..140
    -j 2 --seed 5)
foreach(f parameters.txt scenario.txt instances.txt mission.json target-runner best-controller
          README.md)
  if(NOT EXISTS ${OUT}/tune/${f})
    message(FATAL_ERROR "irace-export wrote no ${f}")
  endif()
endforeach()
string(TIMESTAMP t0 "%s")
cli_run(irace ${RSCRIPT} -e "irace::irace.cmdline()" --scenario ${OUT}/tune/scenario.txt)
string(TIMESTAMP t1 "%s")
math(EXPR seconds "${t1} - ${t0}")
file(WRITE ${OUT}/irace-output.txt "${out}")
if(NOT out MATCHES "# Best configurations as commandlines[^\n]*\n *[0-9]+ +([^\n]+)\n")
  message(FATAL_ERROR "irace printed no best configuration:\n${out}")
endif()
string(STRIP "${CMAKE_MATCH_1}" printed_best)
cli_run(best-controller ${OUT}/tune/best-controller)
message(STATUS "irace (${seconds} s): ${err}")
file(READ ${OUT}/tune/best.txt best)
string(STRIP "${best}" best)
expect_equal("best.txt against irace's printed best" "${best}" "${printed_best}")
cli_run(show ${PHORMICA} show ${OUT}/tune/best.blob)
if(NOT out MATCHES "PFSM")
  message(FATAL_ERROR "phormica show cannot read irace's best blob:\n${out}")
endif()

# The costs irace recorded for its best configuration, seed by seed.
# (An R file, as semicolons would split a CMake argument.)
file(WRITE ${OUT}/costs.R "r <- irace::read_logfile('${OUT}/tune/irace.Rdata')
e <- irace::getFinalElites(r, n = 1)
cost <- r$experiments[, as.character(e$.ID.)]
instance <- r$state$.irace$instancesList$instance[seq_along(cost)]
seed <- r$scenario$instances[instance]
k <- !is.na(cost)
cat(paste0(seed[k], ' ', as.character(cost[k]), '\\n'), sep = '')
")
cli_run(costs ${RSCRIPT} --vanilla ${OUT}/costs.R)
string(REGEX MATCHALL "[^\n]+" pairs "${out}")
list(LENGTH pairs n)
if(n LESS 5)
  message(FATAL_ERROR "irace's best has fewer than firstTest = 5 costs:\n${out}")
endif()
foreach(pair ${pairs})
  string(STRIP "${pair}" pair)
  string(REPLACE " " ";" pair "${pair}")
  list(GET pair 0 seed)
  list(GET pair 1 cost)
  cli_run(simulate-best ${PHORMICA} simulate -m ${MISSION} -c ${OUT}/tune/best.blob -s ${seed} -j 1)
  if(NOT out MATCHES "\n${seed}\t([^\n]+)\n")
    message(FATAL_ERROR "no score for seed ${seed}:\n${out}")
  endif()
  negated("${CMAKE_MATCH_1}" expected)
  expect_equal("irace's cost of its best on seed ${seed}" "${cost}" "${expected}")
endforeach()
message(STATUS "irace's best scored minus its recorded cost on all ${n} seeds it raced on")
