// Escaping text for XML and HTML output (SVG pictures, the HTML transcript, coverage
// reports). Text from users and grammar files reaches those pages, so the escaper is strict.
#pragma once

#include <string>
#include <string_view>

namespace construe::text {

// `text` made safe as XML/HTML character data and as a quoted attribute value: & < > " '
// become entities, control characters that XML 1.0 forbids (all below U+0020 but tab,
// newline and carriage return; U+007F; U+FFFE, U+FFFF) are dropped, and bytes that are not
// UTF-8 become U+FFFD.
std::string escape_markup(std::string_view text);

}  // namespace construe::text
