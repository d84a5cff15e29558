#include <iostream>

#include "commands.hpp"

namespace ecgc::cli {

int run_build(Args) {
  std::cerr << "ecgc build: the table writer is not part of this build yet\n";
  return 2;
}

int run_dump(Args) {
  std::cerr << "ecgc dump: the table reader is not part of this build yet\n";
  return 2;
}

}  // namespace ecgc::cli
