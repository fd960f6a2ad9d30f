#include "arguments.h"

#include <cstring>

namespace isbs::python {

namespace py = pybind11;

namespace {

/// repr(value), cut to 60 characters.
std::string short_repr(py::handle value) {
    std::string text = py::repr(value).cast<std::string>();
    return text.size() > 60 ? text.substr(0, 57) + "..." : text;
}

}  // namespace

bool is_bool(py::handle value) {
    const char* type = Py_TYPE(value.ptr())->tp_name;  // numpy 2 calls numpy.bool_ numpy.bool
    return PyBool_Check(value.ptr()) || std::strcmp(type, "numpy.bool_") == 0 || std::strcmp(type, "numpy.bool") == 0;
}

void wrong_type(const std::string& name, const std::string& expected, py::handle got) {
    const std::string value = got.is_none() ? "None" : std::string(Py_TYPE(got.ptr())->tp_name) + " " + short_repr(got);
    throw py::type_error(name + ": expected " + expected + ", got " + value);
}

std::string text_argument(py::handle value, const std::string& name) {
    if (!PyUnicode_Check(value.ptr())) wrong_type(name, "a str", value);
    Py_ssize_t size = 0;
    const char* data = PyUnicode_AsUTF8AndSize(value.ptr(), &size);
    if (data == nullptr) {
        PyErr_Clear();
        throw py::value_error(name + ": not encodable as UTF-8 (a lone surrogate) in " + short_repr(value));
    }
    std::string text(data, static_cast<std::size_t>(size));
    if (const auto nul = text.find('\0'); nul != std::string::npos)
        throw py::value_error(name + ": a NUL character at offset " + std::to_string(nul) + " of " + short_repr(value));
    return text;
}

std::optional<std::string> optional_text_argument(py::handle value, const std::string& name) {
    if (value.is_none()) return std::nullopt;
    return text_argument(value, name);
}

std::string path_argument(py::handle value, const std::string& name) {
    if (PyUnicode_Check(value.ptr()) || !py::hasattr(value, "__fspath__")) {
        if (!PyUnicode_Check(value.ptr())) wrong_type(name, "a str or an os.PathLike (pathlib.Path)", value);
        return text_argument(value, name);
    }
    const py::object path = py::module_::import("os").attr("fspath")(value);
    if (!PyUnicode_Check(path.ptr())) wrong_type(name, "a str or an os.PathLike of str", path);
    return text_argument(path, name);
}

std::optional<std::string> optional_path_argument(py::handle value, const std::string& name) {
    if (value.is_none()) return std::nullopt;
    return path_argument(value, name);
}

std::vector<std::string> text_list_argument(py::handle value, const std::string& name) {
    PyObject* object = value.ptr();
    if (!PySequence_Check(object) || PyUnicode_Check(object) || PyBytes_Check(object) || PyByteArray_Check(object))
        wrong_type(name, "a list of str", value);
    std::vector<std::string> texts;
    for (const py::handle item : py::reinterpret_borrow<py::sequence>(value))
        texts.push_back(text_argument(item, name + "[" + std::to_string(texts.size()) + "]"));
    return texts;
}

std::vector<std::pair<std::string, py::object>> dict_argument(py::handle value, const std::string& name) {
    std::vector<std::pair<std::string, py::object>> entries;
    if (value.is_none()) return entries;
    if (!PyDict_Check(value.ptr())) wrong_type(name, "a dict {str: value} or None", value);
    for (const auto& [key, item] : py::reinterpret_borrow<py::dict>(value)) {
        if (!PyUnicode_Check(key.ptr())) wrong_type(name, "str keys", key);
        entries.emplace_back(text_argument(key, name + " key"), py::reinterpret_borrow<py::object>(item));
    }
    return entries;
}

double number_argument(py::handle value, const std::string& name) {
    if (is_bool(value) || PyBytes_Check(value.ptr()) || PyByteArray_Check(value.ptr()))
        wrong_type(name, "a number", value);
    const auto number = py::reinterpret_steal<py::object>(PyNumber_Float(value.ptr()));
    if (!number) {
        const py::error_already_set error;
        const std::string message = name + ": " + py::str(error.value()).cast<std::string>();
        if (error.matches(PyExc_TypeError)) throw py::type_error(message);
        throw py::value_error(message);  // ValueError (float('x')), OverflowError (float(10**400))
    }
    return PyFloat_AsDouble(number.ptr());
}

bool flag_argument(py::handle value, const std::string& name) {
    if (!is_bool(value)) wrong_type(name, "True or False", value);
    return PyObject_IsTrue(value.ptr()) == 1;
}

}  // namespace isbs::python
