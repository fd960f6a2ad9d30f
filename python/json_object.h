#pragma once
// JSON values (what `isbs simulate --json` and summary.json hold) as Python objects:
// null → None, booleans, numbers, strings, arrays → list, objects → dict (in order).

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace isbs::python {

pybind11::object to_python(const nlohmann::ordered_json& value);

}  // namespace isbs::python
