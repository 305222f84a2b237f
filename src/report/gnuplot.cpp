#include "gnuplot.hpp"

#include <fmt/format.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

extern char** environ;

namespace adrc::report::gnuplot {
namespace {

// Starts gnuplot on one script, stderr to err; returns the pid.
pid_t spawn(const std::string& gp, const std::string& err) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  char arg0[] = "gnuplot";
  std::string gp_arg = gp;
  char* argv[] = {arg0, gp_arg.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &fa, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0)
    throw OutputError(rc == ENOENT ? std::string("gnuplot not found on PATH: install Debian's gnuplot-nox (apt-get "
                                                 "install gnuplot-nox); adrc reproduce also takes --no-figures")
                                   : std::string("cannot run gnuplot: ") + std::strerror(rc));
  return pid;
}

// Waits for pid; "" if it exited with 0, else what went wrong with its stderr.
std::string wait(pid_t pid, const std::string& err, const std::string& file) {
  int status = 0;
  std::string what;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return std::string("waiting for gnuplot: ") + std::strerror(errno);
  std::ifstream ef(err);
  std::stringstream es;
  es << ef.rdbuf();
  ef.close();
  std::error_code ec;
  std::filesystem::remove(err, ec);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    what = "gnuplot failed on the script for " + file + " (exit status " + std::to_string(WEXITSTATUS(status)) +
           "): " + es.str();
  return what;
}

}  // namespace

std::string quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string terminal(std::size_t width, std::size_t height) {
  return fmt::format("set terminal pngcairo size {},{} enhanced font 'Sans,10'\n", width, height);
}

bool log_axis(double lo, double hi) { return lo > 0 && hi / lo > 100; }

std::string axis(char name, const std::string& label, bool log) {
  std::string s;
  if (log) s += fmt::format("set logscale {0}\nset format {0} '%g'\n", name);
  return s + fmt::format("set {}label {} noenhanced\n", name, quote(label + (log ? " (log)" : "")));
}

void render(const StagedDir& dir, const std::string& preamble, const std::vector<Figure>& figures,
            const std::string& kept, const std::string& header) {
  if (figures.empty()) return;
  std::vector<pid_t> pids;
  std::vector<std::string> scripts, errs;
  std::string failure;
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const std::string name = fmt::format(".figure{}.gp", i);
    dir.write(name, "cd " + quote(dir.staging().string()) + "\n" + preamble + figures[i].commands);
    scripts.push_back((dir.staging() / name).string());
    errs.push_back(scripts.back() + ".stderr");
    try {
      pids.push_back(spawn(scripts.back(), errs.back()));
    } catch (const OutputError& e) {
      failure = e.what();
      break;
    }
  }
  for (std::size_t i = 0; i < pids.size(); ++i) {
    const std::string w = wait(pids[i], errs[i], figures[i].file);
    if (failure.empty()) failure = w;
  }
  std::error_code ec;
  for (const std::string& s : scripts) std::filesystem::remove(s, ec);
  if (!failure.empty()) throw OutputError(failure);
  std::string all = header + preamble;
  for (const Figure& f : figures) all += f.commands;
  dir.write(kept, all);
}

}  // namespace adrc::report::gnuplot
