#include "errors.hpp"

#include <string>

#include "occnav/core/error.hpp"

namespace occnav::py_bind {

namespace py = pybind11;

namespace {

PyObject* g_input_error = nullptr;  // the Python class, alive for the interpreter's lifetime

// The offending value as the message shows it: the text after the last "got " ("" if none).
std::string value_of(const std::string& message) {
  const auto pos = message.rfind("got ");
  return pos == std::string::npos ? "" : message.substr(pos + 4);
}

void raise_input_error(const InputError& e) {
  const SourceLocation& w = e.where();
  py::object cls = py::reinterpret_borrow<py::object>(g_input_error);
  py::object exc = cls(e.what());
  exc.attr("file") = w.file;
  exc.attr("line") = w.line;
  exc.attr("column") = w.column;
  exc.attr("key") = w.key_path;
  exc.attr("value") = value_of(e.what());
  PyErr_SetObject(g_input_error, exc.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
  g_input_error = PyErr_NewExceptionWithDoc(
      "occnav.InputError",
      "Bad input (a scenario, suite, parameter or call): the message names file, line, key and value.\n"
      "Attributes: file, line, column (0 when unknown), key (the key path), value (as the message shows it).",
      PyExc_ValueError, nullptr);
  if (!g_input_error) throw py::error_already_set();
  m.add_object("InputError", py::handle(g_input_error));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise_input_error(e);
    } catch (const InternalError& e) {
      PyErr_SetString(PyExc_RuntimeError, (std::string("occnav internal error: ") + e.what()).c_str());
    }
  });
}

}  // namespace occnav::py_bind
