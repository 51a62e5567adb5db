#include "python/src/arguments.hpp"

#include <cstring>

#include "core/util/exit_codes.hpp"

namespace py = pybind11;

namespace railcar::python {

namespace {

[[noreturn]] void wrong_type(const char* keyword, const char* expected, const py::handle& v) {
  throw py::type_error(std::string(keyword) + ": expected " + expected + ", got " + described(v));
}

bool is_bool(const py::handle& v) {
  // numpy.bool_ (numpy.bool in NumPy 2) is no int subclass: known by its type's name, without importing NumPy.
  const char* name = Py_TYPE(v.ptr())->tp_name;
  return PyBool_Check(v.ptr()) || std::strcmp(name, "numpy.bool_") == 0 || std::strcmp(name, "numpy.bool") == 0;
}

}  // namespace

std::string without_nul(std::string s, const char* keyword) {
  if (s.find('\0') != std::string::npos)
    throw BadInput(std::string(keyword) + ": the text has an embedded NUL character (at " +
                   std::to_string(s.find('\0')) + "); a path or word cannot hold one");
  return s;
}

std::string described(const py::handle& v) {
  std::string r = py::repr(v).cast<std::string>();
  if (r.size() > 60) r = r.substr(0, 57) + "...";
  return std::string(Py_TYPE(v.ptr())->tp_name) + " " + r;
}

double number_argument(const py::handle& v, const char* keyword) {
  if (!is_bool(v) && !PyUnicode_Check(v.ptr()) && !PyBytes_Check(v.ptr())) {
    if (PyFloat_Check(v.ptr())) return PyFloat_AsDouble(v.ptr());
    if (PyIndex_Check(v.ptr()) || py::isinstance(v, py::module_::import("numbers").attr("Real"))) {
      const double x = PyFloat_AsDouble(v.ptr());
      if (x == -1.0 && PyErr_Occurred()) {  // an int beyond the doubles (OverflowError)
        PyErr_Clear();
        throw BadInput(std::string(keyword) + ": " + described(v) + " is beyond the range of a double");
      }
      return x;
    }
  }
  wrong_type(keyword, "a number (int or float)", v);
}

long long whole_argument(const py::handle& v, const char* keyword, long long lo, long long hi) {
  if (is_bool(v) || !PyIndex_Check(v.ptr())) wrong_type(keyword, "a whole number (int)", v);
  const py::int_ i = py::reinterpret_steal<py::int_>(PyNumber_Index(v.ptr()));
  if (!i) throw py::error_already_set();
  int overflow = 0;
  const long long x = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
  if (overflow != 0 || x < lo || x > hi)
    throw BadInput(std::string(keyword) + ": expected a whole number in [" + std::to_string(lo) + ", " +
                   std::to_string(hi) + "], got " + py::repr(i).cast<std::string>());
  return x;
}

bool flag_argument(const py::handle& v, const char* keyword) {
  if (!is_bool(v)) wrong_type(keyword, "True or False", v);
  return PyObject_IsTrue(v.ptr()) == 1;
}

std::string text_argument(const py::handle& v, const char* keyword) {
  if (!PyUnicode_Check(v.ptr())) wrong_type(keyword, "a str", v);
  return without_nul(v.cast<std::string>(), keyword);
}

std::string path_argument(const py::handle& v, const char* keyword) {
  if (PyUnicode_Check(v.ptr())) return without_nul(v.cast<std::string>(), keyword);
  if (py::hasattr(v, "__fspath__")) {
    const py::object p = py::module_::import("os").attr("fspath")(v);
    if (PyUnicode_Check(p.ptr())) return without_nul(p.cast<std::string>(), keyword);
  }
  wrong_type(keyword, "a file path (str or os.PathLike)", v);
}

std::vector<std::string> texts_argument(const py::handle& v, const char* keyword) {
  if (PyUnicode_Check(v.ptr())) return {text_argument(v, keyword)};
  if (!py::isinstance<py::list>(v) && !py::isinstance<py::tuple>(v)) wrong_type(keyword, "a str or a list of str", v);
  std::vector<std::string> texts;
  for (const py::handle& x : v) {
    if (!PyUnicode_Check(x.ptr())) wrong_type(keyword, "a str or a list of str", x);
    texts.push_back(text_argument(x, keyword));
  }
  return texts;
}

std::vector<double> numbers_argument(const py::handle& v, const char* keyword) {
  if (PyUnicode_Check(v.ptr()) || PyBytes_Check(v.ptr()) || !py::hasattr(v, "__iter__"))
    wrong_type(keyword, "a list of numbers", v);
  std::vector<double> xs;
  for (const py::handle& x : v) xs.push_back(number_argument(x, keyword));
  return xs;
}

}  // namespace railcar::python
