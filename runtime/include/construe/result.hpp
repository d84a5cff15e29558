// Errors as values at module boundaries: a Boost.Outcome result whose error is a plain
// struct. Reading value() of a failed result throws bad_result_access_with<E>.
#pragma once

#include <boost/outcome/basic_result.hpp>
#include <boost/outcome/policy/throw_bad_result_access.hpp>
#include <boost/outcome/success_failure.hpp>
#include <string>

namespace construe {

template <class T, class E>
using Result =
    boost::outcome_v2::basic_result<T, E,
                                    boost::outcome_v2::policy::throw_bad_result_access<E, void>>;

using boost::outcome_v2::failure;

// The error of most runtime operations: a message for the user.
struct Error {
  std::string message;
};

}  // namespace construe
