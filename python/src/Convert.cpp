// numpy <-> C++ conversions and the exception mapping (Convert.h).
#include "Convert.h"

#include "exotendon/core/Errors.h"

namespace exotendon::python {

py::array_t<double> toArray(const std::vector<double>& values) {
    py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
    std::copy(values.begin(), values.end(), out.mutable_data());
    return out;
}

py::array_t<double> toMatrix(const std::vector<std::vector<double>>& rows, std::size_t columns) {
    py::array_t<double> out(
        {static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(columns)});
    auto view = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < rows.size(); ++i)
        for (std::size_t j = 0; j < columns; ++j)
            view(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) =
                j < rows[i].size() ? rows[i][j] : 0.0;
    return out;
}

std::vector<double> fromArray(const py::handle& values, const std::string& name) {
    py::array_t<double, py::array::c_style | py::array::forcecast> a;
    try {
        a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
    } catch (const py::error_already_set&) {
        a = {};
    }
    if (!a || a.ndim() != 1)
        throw InputError("array " + name + ": expected a one-dimensional array of numbers");
    return std::vector<double>(a.data(), a.data() + a.size());
}

namespace {
// The Python classes, created once at import (module lifetime: the interpreter's).
PyObject* errorClass = nullptr;
PyObject* inputErrorClass = nullptr;
PyObject* parameterErrorClass = nullptr;
PyObject* numericalErrorClass = nullptr;

PyObject* newClass(py::module_& module, const char* name, PyObject* base, const char* doc) {
    const std::string qualified = std::string("exotendon.") + name;
    PyObject* cls = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
    if (!cls) throw py::error_already_set();
    module.attr(name) = py::reinterpret_borrow<py::object>(cls);
    return cls;
}
/// A library parameter's name as the Python keyword that sets it: camelCase to snake_case
/// (heelStrikes → heel_strikes), and the few keywords named otherwise.
std::string pythonName(const std::string& name) {
    if (name == "stiffnessRotational") return "stiffness_rot";
    if (name == "stiffnessGrid" || name == "stiffness") return "stiffness";
    std::string out;
    for (char c : name) {
        if (c >= 'A' && c <= 'Z') {
            out += '_';
            out += static_cast<char>(c - 'A' + 'a');
        } else {
            out += c;
        }
    }
    return out;
}
}  // namespace

void registerExceptions(py::module_& module) {
    errorClass = newClass(module, "Error", PyExc_RuntimeError,
                          "Every error of exotendon (the C++ library's exceptions).");
    inputErrorClass = newClass(module, "InputError", errorClass,
                               "A bad input: file, array, option value (names what and where).");
    parameterErrorClass =
        newClass(module, "ParameterError", errorClass,
                 "A bad parameter: a model file's key, or a keyword of the call (names it).");
    numericalErrorClass = newClass(module, "NumericalError", errorClass,
                                   "A numerical failure (names the time and the cause).");
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const SettingError& e) {  // a setting of the call: its Python keyword named
            PyErr_SetString(parameterErrorClass, e.render(pythonName).c_str());
        } catch (const InputError& e) {
            PyErr_SetString(inputErrorClass, e.what());
        } catch (const ParameterError& e) {  // a model file's key
            PyErr_SetString(parameterErrorClass, e.what());
        } catch (const NumericalError& e) {
            PyErr_SetString(numericalErrorClass, e.what());
        } catch (const Error& e) {  // another of the library's (e.g. ConcurrentWriteError)
            PyErr_SetString(errorClass, e.what());
        }
    });
}

}  // namespace exotendon::python
