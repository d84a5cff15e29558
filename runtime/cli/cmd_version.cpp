#include <iostream>

#include "commands.hpp"
#include "construe/version.hpp"

namespace construe::cli {

int run_version(Args) {
  std::cout << "ecg " << construe::kVersion << '\n';
  return 0;
}

}  // namespace construe::cli
