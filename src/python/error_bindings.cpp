#include <cerrno>

#include "bindings.h"
#include "util/errors.h"

namespace ccbn::python {

namespace py = pybind11;

void bind_errors(py::module_& m) {
    static py::exception<CancelledError> cancelled(m, "CancelledError", PyExc_RuntimeError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const FileAccessError& e) {
            const std::string what = e.what();
            const bool missing = what.find("no such file") != std::string::npos;
            PyErr_SetString(missing ? PyExc_FileNotFoundError : PyExc_OSError, what.c_str());
        } catch (const InputError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const OutputError& e) {
            PyErr_SetString(PyExc_OSError, e.what());
        } catch (const CancelledError& e) {
            cancelled(e.what());
        } catch (const SolverError& e) {
            PyErr_SetString(PyExc_RuntimeError, e.what());
        }
    });
}

}  // namespace ccbn::python
