#include "builder.hpp"

#include <chrono>

#include "construe/process/process.hpp"

namespace construe::serve {

namespace {

constexpr std::chrono::milliseconds kLimit{60000};

// The last non-empty line of a program's error output.
std::string last_line(const std::string& text) {
  auto end = text.find_last_not_of("\n ");
  if (end == std::string::npos) return "";
  auto begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1,
                     end - (begin == std::string::npos ? 0 : begin + 1) + 1);
}

std::string ran_badly(const std::string& what, const process::Finished& r) {
  if (r.timed_out)
    return what + " took longer than " + std::to_string(kLimit.count() / 1000) + " s";
  const std::string why = last_line(r.err);
  return what + " failed (exit status " + std::to_string(r.exit_code) + ")" +
         (why.empty() ? "" : ": " + why);
}

}  // namespace

BuildOutcome build_grammar(const std::filesystem::path& ecgc, const std::filesystem::path& prefs,
                           const std::filesystem::path& out) {
  const auto t0 = std::chrono::steady_clock::now();
  BuildOutcome b;
  auto finish = [&]() -> BuildOutcome {
    b.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return b;
  };
  const process::Options limited{{}, kLimit, {}, {}};
  auto lint = process::run({ecgc.string(), "lint", prefs.string(), "--format", "json"}, limited);
  if (!lint) {
    b.message = lint.error().message;
    return finish();
  }
  b.diagnostics = nlohmann::json::parse(lint.value().out, nullptr, false);
  if (!b.diagnostics.is_array()) {
    b.diagnostics = nlohmann::json::array();
    b.message = ran_badly("ecgc lint", lint.value());
    return finish();
  }
  for (const auto& d : b.diagnostics) {
    const std::string severity = d.value("severity", "");
    if (severity == "error") ++b.errors;
    if (severity == "warning") ++b.warnings;
  }
  if (b.errors > 0 || lint.value().exit_code > 1 || lint.value().exit_code < 0 ||
      lint.value().timed_out) {
    b.message = b.errors > 0 ? std::to_string(b.errors) + " error(s) in the grammar; no table built"
                             : ran_badly("ecgc lint", lint.value());
    return finish();
  }
  auto build = process::run({ecgc.string(), "build", prefs.string(), "-o", out.string()}, limited);
  if (!build) {
    b.message = build.error().message;
    return finish();
  }
  if (!build.value().ok()) {
    b.message = ran_badly("ecgc build", build.value());
    return finish();
  }
  b.ok = true;
  b.table = out.string();
  // ecgc says "OUT: counts; bytes in T ms"; the temporary file name says nothing to people.
  std::string said = last_line(build.value().out);
  const auto colon = said.find(": ");
  b.message = "built: " + (colon == std::string::npos ? said : said.substr(colon + 2));
  return finish();
}

}  // namespace construe::serve
