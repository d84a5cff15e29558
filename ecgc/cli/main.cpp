#include <iostream>

int main() {
  std::cerr << "ecgc: under construction\n";
  return 2;
}
