// Subcommand registration for the `phormica` command.
//
// Exit codes of every subcommand: 0 success, 2 bad input (one line on stderr naming what was
// wrong), 1 internal error. A handler reports bad input by throwing cli::BadInput.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>

namespace phormica::cli {

// Bad input from the user (a file, a token, an option value): exit status 2.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The command could not reach its goal for a reason outside the input (a robot that does not
// answer, a link that dropped): exit status 1, the message printed as it is.
struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

constexpr int kExitOk = 0;
constexpr int kExitInternal = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitDiverged = 3;  // replay: an output differs from the log (docs/hil.md)

// A command that has printed its own report and ends with this exit status.
struct ExitStatus {
  int code;
};

// Each group adds its subcommands to the application. The callback stored with
// CLI::App::callback runs the command; it may throw BadInput.
void register_controller_commands(CLI::App& app);  // compile, decompile, show, dot
void register_compare_commands(CLI::App& app);     // compare
void register_design_commands(CLI::App& app);      // design
void register_flash_commands(CLI::App& app);       // flash-dspic
void register_irace_commands(CLI::App& app);       // irace-export
void register_sim_commands(CLI::App& app);         // missions, simulate
void register_replay_commands(CLI::App& app);      // replay, hil-record
void register_remote_commands(CLI::App& app);      // upload, start, stop, status, logs
void register_robot_commands(CLI::App& app);       // segment, calibrate

}  // namespace phormica::cli
