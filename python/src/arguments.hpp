// Python values to the values railcar's options take. pybind11's own casters
// take True for 1, nan for True, 1.9 for seed 1 and a str with a NUL as its
// truncated prefix, and say "Unable to cast Python instance to C++ type" when
// they refuse; these refuse what the command line would not read, with
// railcar's message: the keyword and what was expected. A value of the wrong
// type is a TypeError; one of the right type but unusable (a NUL in a text, a
// whole number out of range) is BadInput, a ValueError.
#pragma once

#include <string>
#include <vector>

#include <pybind11/pybind11.h>

namespace railcar::python {

/// A real number: int, float or a NumPy real scalar; not a bool or a str.
double number_argument(const pybind11::handle& v, const char* keyword);

/// A whole number in [lo, hi]: int or a NumPy integer (anything with
/// __index__); not a bool, not a float, even 2.0.
long long whole_argument(const pybind11::handle& v, const char* keyword, long long lo, long long hi);

/// True or False (a Python or NumPy bool); not 0, 1, nan or a str.
bool flag_argument(const pybind11::handle& v, const char* keyword);

/// A str without an embedded NUL character.
std::string text_argument(const pybind11::handle& v, const char* keyword);

/// `s` itself, or BadInput naming the keyword if it holds a NUL character.
std::string without_nul(std::string s, const char* keyword);

/// A file path: a str or an os.PathLike giving one, without an embedded NUL.
std::string path_argument(const pybind11::handle& v, const char* keyword);

/// A str (one text) or a list or tuple of them.
std::vector<std::string> texts_argument(const pybind11::handle& v, const char* keyword);

/// A list, tuple or 1-D NumPy array of real numbers (number_argument each).
std::vector<double> numbers_argument(const pybind11::handle& v, const char* keyword);

/// "float 1.5", "bool True", "str '9'": how a message names the value given.
std::string described(const pybind11::handle& v);

}  // namespace railcar::python
