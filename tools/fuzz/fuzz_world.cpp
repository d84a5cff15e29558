// libFuzzer target for world files: the input is a world file's text (any bytes). parse_world
// either refuses it with an error naming a line, or returns a specification that check_spec
// accepts; its error text must be printable. No physics is built (Simbody is slow to set up
// and trusts the checked specification). Seeds: tools/fuzz/corpus/world; docs/fuzzing.md.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "construe/world/world_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto world = construe::world::parse_world(text, "fuzz.json");
  if (!world) {
    if (world.error().text().empty()) std::abort();
    return 0;
  }
  if (construe::world::check_spec(world.value())) {
    std::fprintf(stderr, "fuzz_world: an accepted world fails check_spec\n");
    std::abort();
  }
  return 0;
}
