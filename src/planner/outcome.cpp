#include "artiplan/outcome.hpp"

namespace artiplan {

const char* to_string(Code code) {
  switch (code) {
    case Code::ok:
      return "ok";
    case Code::invalid_plan:
      return "invalid plan";
    case Code::bad_input:
      return "bad input";
    case Code::unsupported:
      return "unsupported";
    case Code::unsolvable:
      return "unsolvable";
    case Code::time_limit:
      return "time limit";
    case Code::memory_limit:
      return "memory limit";
    case Code::perception:
      return "perception failed";
    case Code::unreachable:
      return "unreachable";
    case Code::aborted:
      return "aborted";
    case Code::not_found:
      return "no plan found";
    case Code::internal:
      return "internal error";
  }
  return "unknown";
}

}  // namespace artiplan
