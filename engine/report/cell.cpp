#include "engine/report/cell.h"

namespace jumpsweep::report {

Entry Entry::Number(double v, Unit unit, int digits) {
  Entry e;
  e.kind = Kind::kNumber;
  e.number = v;
  e.unit = unit;
  e.digits = digits;
  return e;
}

Entry Entry::Best(const std::string& at, double v, int ok, int of) {
  Entry e = Number(v, Unit::kMetre);
  e.kind = Kind::kBest;
  e.at = at;
  e.ok = ok;
  e.of = of;
  return e;
}

Entry Entry::Without(Kind kind) {
  Entry e;
  e.kind = kind;
  return e;
}

Entry Entry::Without(RunStatus status) {
  return Without(status == RunStatus::kInfeasible ? Kind::kInfeasible
                 : status == RunStatus::kFailed   ? Kind::kFailed
                                                  : Kind::kMissing);
}

Entry Entry::NotAvailable(Why why, const std::string& operand, Kind operand_kind) {
  Entry e = Without(Kind::kNotAvailable);
  e.why = why;
  e.operand = operand;
  e.operand_kind = operand_kind;
  return e;
}

const char* KindName(Entry::Kind kind) {
  switch (kind) {
    case Entry::Kind::kInfeasible: return StatusName(RunStatus::kInfeasible);
    case Entry::Kind::kFailed: return StatusName(RunStatus::kFailed);
    case Entry::Kind::kNotAvailable: return "n/a";
    case Entry::Kind::kMissing: return "missing";
    default: return StatusName(RunStatus::kOk);  // a number: its run was ok
  }
}

}  // namespace jumpsweep::report
