// adrc_web_eval FUNCTION [--repeat N] < REQUEST.json: the web facade's
// function (controls, evaluate, emit_header or read_table) on the request read
// from stdin, its reply on stdout; `adrc_web_eval version` and
// `adrc_web_eval describe` take no request. The native twin of the WebAssembly module,
// for the tests that compare the two builds (tests/web/) and the benchmark
// (bench/web_tuner.mjs: --repeat N runs it N times and prints the median wall
// time in ms on stderr).
#include <algorithm>
#include <chrono>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "facade.hpp"

int main(int argc, char** argv) {
  const std::string f = argc >= 2 ? argv[1] : "";
  const int repeat = argc == 4 && std::string(argv[2]) == "--repeat" ? std::max(1, std::stoi(argv[3])) : 1;
  if (f == "version" || f == "describe") {
    std::cout << (f == "version" ? adrc::web::version() : adrc::web::describe()) << "\n";
    return 0;
  }
  if ((f != "controls" && f != "evaluate" && f != "emit_header" && f != "read_table") || (argc != 2 && argc != 4)) {
    std::cerr << "usage: adrc_web_eval controls|evaluate|emit_header|read_table [--repeat N] < REQUEST.json\n"
                 "       adrc_web_eval version|describe\n";
    return 2;
  }
  const std::string request((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
  std::string reply;
  std::vector<double> ms;
  for (int k = 0; k < repeat; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    reply = f == "controls"     ? adrc::web::controls(request)
            : f == "evaluate"   ? adrc::web::evaluate(request)
            : f == "read_table" ? adrc::web::read_table(request)
                                : adrc::web::emit_header(request);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  if (repeat > 1) {
    std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
    std::cerr << "median_ms " << ms[ms.size() / 2] << "\n";
  }
  std::cout << reply << "\n";
  return std::cout ? 0 : 1;
}
