#pragma once

namespace construe {
inline constexpr const char* kVersion = "0.1.0";
}  // namespace construe
