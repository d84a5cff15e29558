// The tasks `ecg` can run a dialog for, in one place: each has a name (`--task NAME`, and
// the default tables' name, share/<lang>-<name>.ecgt), a default starting state and a way to
// make its applications (construe/app/application.hpp) from a state file.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "construe/app/application.hpp"
#include "construe/result.hpp"

namespace construe::cli {

struct Task {
  std::string name;
  // The starting state when none is given, found from the executable's folder.
  std::function<std::filesystem::path(const std::filesystem::path& exe_dir)> default_state;
  // The applications of a state file; `seed` starts their generators. The error names the
  // file and what is wrong with it.
  std::function<Result<app::Factory, Error>(const std::filesystem::path& state, std::uint64_t seed)>
      open;
  // The same from a state given as JSON (`ecg serve`: a session's "world"); `source` names
  // where it came from in the error.
  std::function<Result<app::Factory, Error>(const nlohmann::json& state, std::string_view source,
                                            std::uint64_t seed)>
      open_json;
};

// The task every command takes when --task is not given.
inline constexpr std::string_view kDefaultTask = "robot";

const std::vector<Task>& tasks();
// The task of that name, or an error listing the known ones.
Result<const Task*, Error> find_task(std::string_view name);

}  // namespace construe::cli
