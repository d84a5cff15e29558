// `ecgc lsp`: a Language Server Protocol (3.17) server for ECG grammar projects over a pair
// of streams (stdin and stdout). See docs/editor.md for what it serves and how editors
// start it.
#pragma once

#include <istream>
#include <ostream>

namespace ecgc::lsp {

// Serves until the client sends `exit` or the input ends. Returns the process exit status:
// 0 after shutdown then exit, 1 otherwise (as the protocol asks). `log` receives what a
// client shows as the server's log (stderr).
int serve(std::istream& in, std::ostream& out, std::ostream& log);

}  // namespace ecgc::lsp
