// The adrc tool's commands: each is one file (xxx_command.cpp) holding a
// class that declares its options on its CLI11 subcommand and runs, and one
// registration line; main.cpp builds the tool from the registry. A command
// builds its whole output in memory and prints it with print(), so an error
// never leaves a partial report (or partial JSON) on stdout, and it reports
// every failure by throwing: main.cpp is the one error and exit-code path.
//
// Exit codes: 0 success; 2 bad input (a scenario, design, table, data or output
// error, a missing file, a usage error); 3 it ran and nothing is feasible or
// every row failed; 130 interrupted (SIGINT or SIGTERM during a study); 1
// anything unexpected.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace cli {

constexpr int kUnexpected = 1;
constexpr int kBadInput = 2;
constexpr int kAllFailed = 3;
constexpr int kInterrupted = 130;

class Command {
 public:
  virtual ~Command() = default;
  // Declares the options on `sub` (the subcommand, named and described from
  // the registration); they bind to the command's members.
  virtual void add(CLI::App& sub) = 0;
  // After the parse. Throws on failure (Failure for the codes 3 and 130).
  virtual void run() = 0;
};

// A failure with its own exit code: a study where every row failed or
// nothing is feasible (kAllFailed, after the report is printed), an
// interrupted one (kInterrupted), a usage error (kBadInput).
class Failure : public std::runtime_error {
 public:
  Failure(const std::string& message, int code) : std::runtime_error(message), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

struct CommandInfo {
  std::string name;
  std::string description;
  int rank;  // the order in --help
  std::function<std::unique_ptr<Command>()> make;
};

bool register_command(const CommandInfo& info);
// Every registered command, and a StudyCommand (study_command.hpp) for each
// study kind of the registry (report/study_kinds.hpp) that has no command of
// its own, by rank.
std::vector<CommandInfo> commands();

// In a command's file: [[maybe_unused]] const bool registered =
// cli::register_as<MyCommand>("name", rank, "description");
template <class C>
bool register_as(const std::string& name, int rank, const std::string& description) {
  return register_command({name, description, rank, []() -> std::unique_ptr<Command> { return std::make_unique<C>(); }});
}

// Prints text on stdout and flushes; throws if stdout cannot be written.
void print(const std::string& text);

// Prints "adrc: error: message" on stderr (after flushing stdout); returns code.
int error(const std::string& message, int code);

}  // namespace cli
