// The engine's errors as Python exceptions, each with the engine's one-line
// message: InputError (a malformed or missing file: the message names the
// file and line) and OptionError (an impossible parameter: it names the
// key), both ValueError subclasses; std::invalid_argument and
// std::out_of_range arrive as ValueError and IndexError (pybind11's own
// translation), any other std::exception as RuntimeError.
#include "bindings.hpp"
#include "rbfnav/base/error.hpp"

namespace rbfnav::python {

void bind_errors(py::module_& m) {
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<OptionError> option_error(m, "OptionError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input_error(e.what());
    } catch (const OptionError& e) {
      option_error(e.what());
    }
  });
}

}  // namespace rbfnav::python
