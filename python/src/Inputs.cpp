// Models and strides for Python (Bindings.h): every stride comes through the façade's
// loadStrides or stridesFromArrays, so it is checked as the program checks its files.
#include "exotendon/api/Inputs.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>

#include "Bindings.h"
#include "Convert.h"
#include "exotendon/io/ModelFile.h"

namespace exotendon::python {
namespace {

/// How a trial is cut, from the Python keywords.
StrideCutting cuttingOf(bool periodic, const std::optional<std::vector<double>>& heelStrikes,
                        std::size_t resample, double scaleToMass) {
    StrideCutting cutting;
    cutting.periodic = periodic;
    if (heelStrikes) cutting.heelStrikes = *heelStrikes;
    cutting.resample = resample;
    cutting.scaleToMass = scaleToMass;
    return cutting;
}

AngleUnit angleUnitOf(const std::string& unit) {
    if (unit == "rad") return AngleUnit::Radians;
    if (unit == "deg") return AngleUnit::Degrees;
    throw SettingError("angleUnit", unit, "expected 'rad' or 'deg' (the unit is never guessed)");
}

MomentSign momentSignOf(const std::string& sign) {
    if (sign == "plantarflexion") return MomentSign::Plantarflexion;
    if (sign == "opensim") return MomentSign::OpenSim;
    throw SettingError("momentSign", sign,
                       "expected 'plantarflexion' (plantarflexion positive) or 'opensim' "
                       "(OpenSim's inverse dynamics: dorsiflexion positive)");
}

LoadedStrides fromArrays(const Model& model, const py::handle& time, const py::handle& angle,
                         const py::handle& moment, const std::string& angleUnit,
                         const std::string& momentSign, bool periodic,
                         const std::optional<std::vector<double>>& heelStrikes,
                         std::size_t resample, double scaleToMass, const std::string& name) {
    ArrayTrial arrays;
    arrays.time = fromArray(time, "time");
    arrays.angle = fromArray(angle, "angle");
    arrays.moment = fromArray(moment, "moment");
    arrays.angleUnit = angleUnitOf(angleUnit);
    arrays.momentSign = momentSignOf(momentSign);
    arrays.name = name;
    const StrideCutting cutting = cuttingOf(periodic, heelStrikes, resample, scaleToMass);
    py::gil_scoped_release release;
    return stridesFromArrays(model, arrays, cutting);
}

/// The files as the program's options name them (api/Inputs.h StrideFiles).
struct FileArguments {
    std::string stride, kinematics, moments, grf, grfColumn, angleColumn, momentColumn;
    char side = kDefaults.side;
    double grfThreshold = kDefaults.grfThreshold;
};

LoadedStrides fromFiles(const Model& model, const FileArguments& a, bool periodic,
                        const std::optional<std::vector<double>>& heelStrikes, std::size_t resample,
                        double scaleToMass) {
    StrideFiles files;
    files.stride = a.stride;
    files.kinematics = a.kinematics;
    files.moments = a.moments;
    files.grf = a.grf;
    files.grfColumn = a.grfColumn;
    files.grfThreshold = a.grfThreshold;
    files.side = a.side;
    files.angleColumn = a.angleColumn;
    files.momentColumn = a.momentColumn;
    files.cutting = cuttingOf(periodic, heelStrikes, resample, scaleToMass);
    py::gil_scoped_release release;
    return loadStrides(model, files);
}

void bindModel(py::module_& m) {
    py::class_<Model>(m, "Model")
        .def_static("from_file", &Model::fromFile, py::arg("path"))
        .def_static("installed", &Model::installed, py::arg("name"))
        .def_static(
            "from_json",
            [](const std::string& text, const std::string& source) {
                return Model::fromParameters(parseModelJson(text, source));
            },
            py::arg("text"), py::arg("source"))
        .def_property_readonly("name", [](const Model& m) { return m.parameters().name; })
        .def_property_readonly("file", &Model::file)
        .def("to_json", [](const Model& m) { return modelToJson(m.parameters()); });
}

void bindStride(py::module_& m) {
    py::class_<Stride>(m, "Stride")
        .def_property_readonly("time", [](const Stride& s) { return toArray(s.time); })
        .def_property_readonly("angle", [](const Stride& s) { return toArray(s.angle); })
        .def_property_readonly("moment", [](const Stride& s) { return toArray(s.pfMoment); })
        .def_readonly("periodic", &Stride::periodic)
        .def_readonly("period", &Stride::period)
        .def_readonly("index", &Stride::index)
        .def_readonly("source", &Stride::source);
    py::class_<LoadedStrides>(m, "LoadedStrides")
        .def_readonly("strides", &LoadedStrides::strides)
        .def_property_readonly("heel_strikes",
                               [](const LoadedStrides& l) { return toArray(l.heelStrikes); })
        .def_readonly("description", &LoadedStrides::description)
        .def_readonly("files", &LoadedStrides::files)
        .def_property_readonly("warnings",
                               [](const LoadedStrides& l) { return warningList(l.warnings()); });
}

}  // namespace

void bindInputs(py::module_& m) {
    bindModel(m);
    bindStride(m);
    m.def("strides_from_arrays", &fromArrays, py::arg("model"), py::arg("time"), py::arg("angle"),
          py::arg("moment"), py::arg("angle_unit"), py::arg("moment_sign"), py::arg("periodic"),
          py::arg("heel_strikes"), py::arg("resample"), py::arg("scale_to_mass"), py::arg("name"));
    py::class_<FileArguments>(m, "StrideFiles")
        .def(py::init<>())
        .def_readwrite("stride", &FileArguments::stride)
        .def_readwrite("kinematics", &FileArguments::kinematics)
        .def_readwrite("moments", &FileArguments::moments)
        .def_readwrite("grf", &FileArguments::grf)
        .def_readwrite("grf_column", &FileArguments::grfColumn)
        .def_readwrite("grf_threshold", &FileArguments::grfThreshold)
        .def_readwrite("angle_column", &FileArguments::angleColumn)
        .def_readwrite("moment_column", &FileArguments::momentColumn)
        .def_readwrite("side", &FileArguments::side);
    m.def("load_strides", &fromFiles, py::arg("model"), py::arg("files"), py::arg("periodic"),
          py::arg("heel_strikes"), py::arg("resample"), py::arg("scale_to_mass"));
}

}  // namespace exotendon::python
