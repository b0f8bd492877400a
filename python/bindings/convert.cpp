#include "python/bindings/convert.h"

#include <cmath>

#include "engine/sim/timeseries.h"
#include "engine/spec/spec_error.h"

namespace jumpsweep::python {

py::object ToPython(const nlohmann::json& j) {
  using T = nlohmann::json::value_t;
  switch (j.type()) {
    case T::null:
    case T::discarded:
      return py::none();
    case T::boolean:
      return py::bool_(j.get<bool>());
    case T::number_integer:
      return py::int_(j.get<int64_t>());
    case T::number_unsigned:
      return py::int_(j.get<uint64_t>());
    case T::number_float: {
      const double x = j.get<double>();
      return std::isfinite(x) ? py::object(py::float_(x)) : py::object(py::none());
    }
    case T::string:
      return py::str(j.get_ref<const std::string&>());
    case T::array: {
      py::list out(j.size());
      for (size_t i = 0; i < j.size(); ++i) out[i] = ToPython(j[i]);
      return std::move(out);
    }
    case T::object: {
      py::dict out;
      for (auto it = j.begin(); it != j.end(); ++it) out[py::str(it.key())] = ToPython(it.value());
      return std::move(out);
    }
    case T::binary:
      break;
  }
  return py::none();
}

nlohmann::json ToJson(const py::handle& obj, const std::string& where) {
  if (obj.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(obj)) return obj.cast<bool>();
  if (py::isinstance<py::int_>(obj)) {
    try {
      return obj.cast<int64_t>();
    } catch (const py::cast_error&) {
      throw SpecError(where, "integer out of range");
    }
  }
  if (py::isinstance<py::float_>(obj)) return obj.cast<double>();
  if (py::isinstance<py::str>(obj)) return obj.cast<std::string>();
  if (py::isinstance<py::dict>(obj)) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [k, v] : obj.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k)) throw SpecError(where, "keys must be strings");
      const std::string key = k.cast<std::string>();
      out[key] = ToJson(v, where.empty() ? key : where + "." + key);
    }
    return out;
  }
  if (py::isinstance<py::list>(obj) || py::isinstance<py::tuple>(obj)) {
    nlohmann::json out = nlohmann::json::array();
    size_t i = 0;
    for (const py::handle v : obj) out.push_back(ToJson(v, where + "[" + std::to_string(i++) + "]"));
    return out;
  }
  // NumPy scalars and arrays: their Python values (item() / tolist()).
  if (py::hasattr(obj, "tolist") && py::hasattr(obj, "dtype")) return ToJson(obj.attr("tolist")(), where);
  throw SpecError(where, "a value of type " + py::str(py::type::of(obj)).cast<std::string>() +
                             " is not a run-key value (use numbers, strings, booleans, lists and dicts)");
}

py::array_t<double> SamplesArray(const std::vector<std::vector<double>>& rows) {
  py::array_t<double> out({rows.size(), TimeSeriesColumns().size()});
  double* p = out.mutable_data();
  for (const auto& r : rows) p = std::copy(r.begin(), r.end(), p);
  return out;
}

py::dict TableToPython(const store::Table& t) {
  py::list columns;
  for (const auto& h : t.header) columns.append(h);
  py::list rows;
  for (const auto& r : t.rows) {
    py::list row;
    for (const store::Value& v : r) {
      std::visit([&](const auto& x) {
        using V = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<V, std::nullptr_t>) row.append(py::none());
        else row.append(x);
      }, v);
    }
    rows.append(row);
  }
  py::dict out;
  out["columns"] = columns;
  out["rows"] = rows;
  return out;
}

}  // namespace jumpsweep::python
