#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"

int main(int argc, char** argv) {
  try {
    std::vector<std::string> args(argv + 1, argv + argc);
    return segwave::app::run_segwave(args, std::cout, std::cerr);
  } catch (const std::exception& e) {  // run_segwave reports the commands' own failures
    std::cerr << "segwave: internal error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "segwave: internal error: an unknown exception\n";
  }
  return 1;
}
