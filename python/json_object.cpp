#include "json_object.h"

namespace isbs::python {

namespace py = pybind11;

py::object to_python(const nlohmann::ordered_json& value) {
    using Type = nlohmann::ordered_json::value_t;
    switch (value.type()) {
        case Type::null: return py::none();
        case Type::boolean: return py::bool_(value.get<bool>());
        case Type::number_integer: return py::int_(value.get<std::int64_t>());
        case Type::number_unsigned: return py::int_(value.get<std::uint64_t>());
        case Type::number_float: return py::float_(value.get<double>());
        case Type::string: return py::str(value.get_ref<const std::string&>());
        case Type::array: {
            py::list list;
            for (const auto& item : value) list.append(to_python(item));
            return list;
        }
        case Type::object: {
            py::dict dict;
            for (const auto& [key, item] : value.items()) dict[py::str(key)] = to_python(item);
            return dict;
        }
        case Type::binary:
        case Type::discarded: break;
    }
    throw std::logic_error("a JSON value of a type isbs never writes");
}

}  // namespace isbs::python
