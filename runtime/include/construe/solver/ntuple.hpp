// The request the solver carries out (construe/request/request.hpp), under the solver's
// names, and what its headings mean on the floor plan.
#pragma once

#include <optional>
#include <string_view>

#include "construe/request/request.hpp"
#include "construe/world/geometry.hpp"

namespace construe::solver {

using request::Comparison;
using request::Degree;
using request::Distance;
using request::Givenness;
using request::Heading;
using request::LocationDescriptor;
using request::Number;
using request::ObjectDescriptor;
using request::PredicateType;
using request::Predication;
using request::Process;
using request::ProcessKind;
using request::Property;
using request::Query;
using request::Relation;
using request::Request;
using request::ReturnType;
using request::SizeWord;
using request::Wh;

std::string_view to_string(Heading h);
std::string_view to_string(Relation r);
world::Vec2 unit_vector(Heading h);
double yaw_of(Heading h);
// The point a location names (relation "location"), on the floor plan.
std::optional<world::Vec2> point_of(const LocationDescriptor& l);

}  // namespace construe::solver
