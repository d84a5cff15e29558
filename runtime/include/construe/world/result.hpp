// The world module uses the project's one result type (construe/result.hpp) under its own
// namespace, so that its headers read `world::Result` like the rest of the module.
#pragma once

#include "construe/result.hpp"

namespace construe::world {

using construe::failure;
using construe::Result;

}  // namespace construe::world
