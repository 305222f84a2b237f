// ChipLink over qemu-system-arm: the Cortex-M4F firmware
// tests/embedded/cortexm/pil_firmware.cpp on QEMU's mps2-an386 board, started
// as a child process whose stdin and stdout are pipes to this one. The
// firmware reads and writes them through semihosting (target=native: the
// console is QEMU's own stdin/stdout): a 5-byte hello ('P', NY, the measured
// state values per frame, NU, sizeof(Scalar)), then per sample the host
// sends a command byte (ChipLink::Command), y[NY] (and x[NX]) and ua[NU] as
// little-endian floats and reads u[NU] and the
// status byte. finish() closes the chip's input; the firmware then exits
// through semihosting with status 0, which QEMU returns as its own.
//
// The emulator is $ADRC_PIL_QEMU, else qemu-system-arm from PATH. Every read
// waits at most kTimeoutMs; on any error the child is killed.
// Host only (POSIX); C++17.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "chip_link.hpp"

namespace adrc::embedded {

class QemuLink : public ChipLink {
 public:
  static constexpr int kTimeoutMs = 20000;

  // ny, nx, nu: y values, measured-state values (0 without a G term) and u
  // values per frame; the firmware's hello must say the same.
  QemuLink(const std::string& elf, unsigned ny, unsigned nx, unsigned nu) : ny_(ny), nx_(nx), nu_(nu) {
    const char* env = std::getenv("ADRC_PIL_QEMU");
    const std::string qemu = env && *env ? env : "qemu-system-arm";
    int to_chip[2], from_chip[2];
    if (pipe2(to_chip, O_CLOEXEC) != 0) throw std::runtime_error(sys_error("pipe"));
    if (pipe2(from_chip, O_CLOEXEC) != 0) throw std::runtime_error(sys_error("pipe"));
    ::signal(SIGPIPE, SIG_IGN);  // a dead child is an EPIPE error, not the end of this process
    std::vector<std::string> args = {qemu,     "-M",           "mps2-an386", "-nodefaults",
                                     "-display", "none",       "-semihosting-config",
                                     "enable=on,target=native", "-kernel",   elf};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error(sys_error("fork"));
    if (pid_ == 0) {  // child: only async-signal-safe calls until exec
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (dup2(to_chip[0], STDIN_FILENO) < 0 || dup2(from_chip[1], STDOUT_FILENO) < 0) _exit(126);
      execvp(argv[0], argv.data());
      _exit(127);
    }
    close(to_chip[0]);
    close(from_chip[1]);
    in_ = to_chip[1];
    out_ = from_chip[0];
    command_ = qemu + " -M mps2-an386 ... -kernel " + elf;

    std::uint8_t hello[5];
    read_exact(hello, sizeof hello, "reading the firmware's hello");
    if (hello[0] != 'P' || hello[1] != ny || hello[2] != nx || hello[3] != nu || hello[4] != sizeof(float))
      fail("the firmware's hello is " + hello_text(hello) + ", expected 'P' " + std::to_string(ny) + " " +
           std::to_string(nx) + " " + std::to_string(nu) + " 4 (NY, measured state values, NU, float)");
  }
  QemuLink(const QemuLink&) = delete;
  QemuLink& operator=(const QemuLink&) = delete;
  ~QemuLink() override {
    close_fd(in_);
    close_fd(out_);
    if (pid_ > 0) {
      kill(pid_, SIGKILL);  // only the child this link started
      waitpid(pid_, nullptr, 0);
    }
  }

  core::Status command(Command cmd, const float* y, const float* x, const float* ua, float* u) override {
    std::vector<std::uint8_t> frame(1 + 4 * (ny_ + nx_ + nu_));  // cmd, y, x, ua
    frame[0] = cmd;
    std::memcpy(frame.data() + 1, y, 4 * ny_);  // x86-64 and the Cortex-M are both little-endian IEEE 754
    if (nx_) std::memcpy(frame.data() + 1 + 4 * ny_, x, 4 * nx_);
    if (ua) std::memcpy(frame.data() + 1 + 4 * (ny_ + nx_), ua, 4 * nu_);
    write_exact(frame.data(), frame.size());
    std::vector<std::uint8_t> reply(4 * nu_ + 1);
    read_exact(reply.data(), reply.size(), "reading u");
    std::memcpy(u, reply.data(), 4 * nu_);
    return reply.back();
  }

  void finish() override {
    close_fd(in_);  // end of input: the firmware exits with status 0
    std::uint8_t extra;
    if (read_some(&extra, 1, "waiting for the firmware to exit") != 0)
      fail("the firmware sent more bytes than its replies");
    close_fd(out_);
    int status = 0;
    const pid_t pid = pid_;
    pid_ = -1;
    if (waitpid(pid, &status, 0) != pid) throw std::runtime_error(sys_error("waitpid"));
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      throw std::runtime_error(command_ + " ended with " + exit_text(status) + ", expected exit status 0");
  }

  // Both sides evaluate the same sequence of IEEE 754 single operations (the
  // core's loops), each correctly rounded: the M4F's FPv4-SP add, subtract
  // and multiply round to nearest (FPSCR at reset: round to nearest, no
  // flush-to-zero, no default NaN; QEMU emulates them with softfloat), the
  // host's SSE as well. Neither side fuses a*b+c: the firmware is built with
  // -ffp-contract=off (FPv4 has VFMA), the host with ISO -std=c++17, which
  // means the same, on x86-64 without FMA. So u must agree bit for bit.
  double u_tolerance_ulps() const override { return 0; }
  std::string u_tolerance_reason() const override { return "0: the same correctly rounded float operations"; }

  std::string name() const override { return "Cortex-M4F (mps2-an386) in qemu-system-arm"; }

 private:
  static std::string sys_error(const std::string& what) { return what + ": " + std::strerror(errno); }
  static void close_fd(int& fd) {
    if (fd >= 0) close(fd);
    fd = -1;
  }
  static std::string hello_text(const std::uint8_t (&h)[5]) {
    std::string s = h[0] == 'P' ? "'P'" : std::to_string(h[0]);
    for (int i = 1; i < 5; ++i) s += " " + std::to_string(h[i]);
    return s;
  }
  static std::string exit_text(int status) {
    if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
    if (WIFSIGNALED(status)) return "signal " + std::to_string(WTERMSIG(status));
    return "wait status " + std::to_string(status);
  }

  // Closes the pipes, gives the child up to a second to exit (it does once
  // its input ends), else kills it; throws m with how the child ended.
  [[noreturn]] void fail(const std::string& m) {
    close_fd(in_);
    close_fd(out_);
    std::string how = "still running, killed";
    int status = 0;
    for (int i = 0; i < 100 && pid_ > 0; ++i) {
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        how = exit_text(status);
        pid_ = -1;
      } else {
        usleep(10000);
      }
    }
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
      pid_ = -1;
    } else if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
      how += ": the emulator could not be started (set ADRC_PIL_QEMU to qemu-system-arm's path)";
    }
    throw std::runtime_error(m + " (" + command_ + ": " + how + ")");
  }

  // Reads at most n bytes, waiting up to kTimeoutMs; 0 at end of file.
  std::size_t read_some(std::uint8_t* p, std::size_t n, const char* what) {
    pollfd pfd{out_, POLLIN, 0};
    int r;
    do r = poll(&pfd, 1, kTimeoutMs);
    while (r < 0 && errno == EINTR);
    if (r == 0) fail(std::string("no answer within ") + std::to_string(kTimeoutMs) + " ms while " + what);
    if (r < 0) fail(sys_error("poll"));
    ssize_t k;
    do k = read(out_, p, n);
    while (k < 0 && errno == EINTR);
    if (k < 0) fail(sys_error("read"));
    return static_cast<std::size_t>(k);
  }
  void read_exact(std::uint8_t* p, std::size_t n, const char* what) {
    for (std::size_t got = 0; got < n;) {
      const std::size_t k = read_some(p + got, n - got, what);
      if (k == 0) fail(std::string("the firmware's output ended while ") + what);
      got += k;
    }
  }
  void write_exact(const std::uint8_t* p, std::size_t n) {
    for (std::size_t put = 0; put < n;) {
      const ssize_t k = write(in_, p + put, n - put);
      if (k < 0 && errno == EINTR) continue;
      if (k < 0) fail(sys_error("writing to the firmware"));
      put += static_cast<std::size_t>(k);
    }
  }

  unsigned ny_, nx_, nu_;
  pid_t pid_ = -1;
  int in_ = -1, out_ = -1;
  std::string command_;
};

}  // namespace adrc::embedded
