// A stored value (store::Value: NULL, integer, real or text) as the report
// reads it.
#pragma once

#include <string>

#include "engine/store/sqlite.h"

namespace jumpsweep::report {

// "" for NULL, a number in its shortest round-trip form, text as is.
inline std::string Text(const store::Value& v) { return store::ValueToString(v); }

// A number (an integer widened), NaN for NULL or text.
inline double Number(const store::Value& v) { return store::ValueToNumber(v); }

}  // namespace jumpsweep::report
