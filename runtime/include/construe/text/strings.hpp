// Small string helpers shared by every reader of line-based text.
#pragma once

#include <string_view>

namespace construe::text {

// `s` without leading and trailing ASCII white space (space, tab, CR, LF, FF, VT).
std::string_view trim(std::string_view s);

}  // namespace construe::text
