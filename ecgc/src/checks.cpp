// The lint catalogue is ecgc/include/ecgc/checks.hpp (one table, compiled into constants);
// this file checks its order at compile time.
#include "ecgc/checks.hpp"

namespace ecgc {
namespace {

constexpr bool sorted_by_id() {
  for (std::size_t i = 1; i < std::size(kCheckCatalogue); ++i) {
    if (!(kCheckCatalogue[i - 1].id < kCheckCatalogue[i].id)) return false;
    if (static_cast<std::size_t>(kCheckCatalogue[i].check) != i) return false;
  }
  return true;
}
static_assert(sorted_by_id(), "keep ECGC_CHECKS sorted by id");

}  // namespace
}  // namespace ecgc
