# Helpers of the command-line tests that run as `cmake -P` scripts (design, compare, irace-export).
# Commands run in CLI_CHECK_DIR when it is set (before the include), with a 10-minute limit.
set(_cli_check_wd)
if(CLI_CHECK_DIR)
  set(_cli_check_wd WORKING_DIRECTORY ${CLI_CHECK_DIR})
endif()

# Runs the command after `name`; it must exit with status 0. Its stdout and stderr are left in
# `out` and `err` of the caller.
function(cli_run name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e
                  ${_cli_check_wd}
                  TIMEOUT 600)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} failed (${rc}):\n${o}\n${e}")
  endif()
  set(out "${o}" PARENT_SCOPE)
  set(err "${e}" PARENT_SCOPE)
endfunction()

# Runs the command after `needle`; it must exit with `status` ("nonzero": any failure) and
# print `needle` (stdout or stderr), the words that name what was wrong.
function(cli_refused status needle)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e
                  ${_cli_check_wd}
                  TIMEOUT 600)
  string(FIND "${o}${e}" "${needle}" at)
  if(status STREQUAL "nonzero")
    set(bad_status FALSE)
    if(rc EQUAL 0)
      set(bad_status TRUE)
    endif()
  elseif(NOT rc EQUAL status)
    set(bad_status TRUE)
  endif()
  if(bad_status OR at LESS 0)
    string(REPLACE ";" " " shown "${ARGN}")
    message(FATAL_ERROR
            "${shown}: expected status ${status} and '${needle}', got ${rc}:\n${o}\n${e}")
  endif()
endfunction()

# Runs the command after `ranks` under MPIEXEC on that many ranks (as root and oversubscribed, as
# in a CI container); it must exit with status 0. Leak detection is off: LeakSanitizer would
# report OpenMPI's own allocations in sanitizer builds.
function(cli_run_mpi name ranks)
  cli_run(${name} ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0:abort_on_error=1
          ${MPIEXEC} --allow-run-as-root --oversubscribe -np ${ranks} ${ARGN})
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()
