#pragma once
// The arguments of the module's functions, each converted from Python by one rule
// that names the argument in every refusal: TypeError for a value of the wrong type
// (bytes or None where a str is wanted, a str where a list is, a dict key that is not
// a str, a bool where a number is), ValueError for a value of the right type that no
// input can be (a NUL character, text that is not UTF-8). The bindings take
// py::object and convert here: pybind11's own conversions are looser (bytes pass as
// str, None as False) and their failures name no argument.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/pybind11.h>

namespace isbs::python {

/// TypeError "NAME: expected EXPECTED, got TYPE VALUE" (the value's repr, cut short).
[[noreturn]] void wrong_type(const std::string& name, const std::string& expected, pybind11::handle got);

/// True for a Python bool or a numpy.bool_: not a number to any argument, though
/// float() and operator.index() take them.
bool is_bool(pybind11::handle value);

/// A str without NUL characters, as UTF-8.
std::string text_argument(pybind11::handle value, const std::string& name);

/// None, or text_argument.
std::optional<std::string> optional_text_argument(pybind11::handle value, const std::string& name);

/// A file or folder: a str or an os.PathLike naming one with a str (pathlib.Path).
std::string path_argument(pybind11::handle value, const std::string& name);

/// None, or path_argument.
std::optional<std::string> optional_path_argument(pybind11::handle value, const std::string& name);

/// A list, a tuple or another sequence (a numpy array) of str, item i named NAME[i]; a
/// str or bytes alone is not a list of one.
std::vector<std::string> text_list_argument(pybind11::handle value, const std::string& name);

/// None (no entries) or a dict with str keys: its entries in the dict's order.
std::vector<std::pair<std::string, pybind11::object>> dict_argument(pybind11::handle value, const std::string& name);

/// A real number as float() reads it (an int, a float, a numpy scalar, numeric str),
/// not a bool nor bytes; float()'s own refusal is raised again naming NAME.
double number_argument(pybind11::handle value, const std::string& name);

/// True or False (a numpy.bool_ too), nothing else.
bool flag_argument(pybind11::handle value, const std::string& name);

}  // namespace isbs::python
