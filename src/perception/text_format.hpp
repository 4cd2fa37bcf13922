#pragma once
// Number formatting for the perception module's messages and reports.
#include <sstream>
#include <string>

namespace artiplan::perception::detail {

/// `value` with exactly `decimals` digits after the point ("0.125" for 0.125 and 3).
inline std::string fixed(double value, int decimals) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << value;
  return out.str();
}

}  // namespace artiplan::perception::detail
