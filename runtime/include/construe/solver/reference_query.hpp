// The narrow question the specializer may ask the world while it resolves an anaphoric
// "one" or checks a pronoun: which objects does this descriptor fit? It gets names only;
// nothing of the solver's workings.
#pragma once

#include <functional>
#include <string>
#include <vector>
#include "construe/request/request.hpp"

#include "construe/solver/type_oracle.hpp"
#include "construe/world/world.hpp"

namespace construe::solver {

// Names of the objects an object descriptor fits, in world order, whatever its givenness;
// empty when it fits none. Landmarks inside it that are ambiguous count as fitting any of
// their candidates.
using ReferenceQuery =
    std::function<std::vector<std::string>(const request::ObjectDescriptor& descriptor)>;

// A query over the world as it is at each call. The world must outlive the query.
ReferenceQuery make_reference_query(const world::RobotApi& world, TypeOracle isa = default_isa);

// One query, directly.
std::vector<std::string> matching_objects(const request::ObjectDescriptor& descriptor,
                                          const world::RobotApi& world,
                                          const TypeOracle& isa = default_isa);

}  // namespace construe::solver
