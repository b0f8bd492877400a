#include "engine/search/search_stop.h"

namespace jumpsweep::search {

const char* SearchStopName(SearchStop stop) {
  switch (stop) {
    case SearchStop::kNone: return "";
    case SearchStop::kTolX: return "tol_x";
    case SearchStop::kTolFun: return "tol_fun";
    case SearchStop::kCondition: return "condition";
    case SearchStop::kNoEffect: return "no_effect";
    case SearchStop::kBudget: return "budget";
    case SearchStop::kRestartBudget: return "restart budget";
    case SearchStop::kStagnation: return "stagnation";
  }
  return "";
}

}  // namespace jumpsweep::search
