# The typed request (runtime/request): reading and writing n-tuples, and the schema's names.
construe_add_test(test_request
  SOURCES test_request.cpp
  LIBS construe_request construe_test_support)
