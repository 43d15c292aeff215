# The Python module exotendon._core (pybind11) on the C++ library; the pure-Python package
# python/exotendon wraps it (numpy arrays in and out, pandas DataFrames when pandas is present).
# Built by `pip install .` (pyproject.toml, scikit-build-core) or, in a build tree, with
# -DEXOTENDON_BUILD_PYTHON=ON (the module then lands in <build>/python/exotendon/).
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)

# NO_EXTRAS: no link-time optimisation of the whole static library (minutes on two cores).
pybind11_add_module(exotendon_python MODULE NO_EXTRAS src/module.cpp src/Convert.cpp
                    src/Inputs.cpp src/Runs.cpp)
set_target_properties(exotendon_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/python/exotendon")
target_link_libraries(exotendon_python PRIVATE exotendon exotendon_warnings)

# In a build tree, the package next to the module (so that PYTHONPATH=<build>/python works) and
# the project's files it ships (models/, data/) under exotendon/share.
file(GLOB EXOTENDON_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exotendon/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/exotendon/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/exotendon/py.typed)
foreach(file ${EXOTENDON_PY_FILES})
    get_filename_component(name ${file} NAME)
    configure_file(${file} "${PROJECT_BINARY_DIR}/python/exotendon/${name}" COPYONLY)
endforeach()
file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/python/exotendon/share")
foreach(folder models data)
    file(REMOVE "${PROJECT_BINARY_DIR}/python/exotendon/share/${folder}")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${folder}"
         "${PROJECT_BINARY_DIR}/python/exotendon/share/${folder}" SYMBOLIC)
endforeach()

# The wheel (install component "python"): the module beside the package scikit-build-core copies
# from python/exotendon, and the project's files.
install(TARGETS exotendon_python LIBRARY DESTINATION exotendon COMPONENT python)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/models/" DESTINATION exotendon/share/models
        COMPONENT python)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/data/" DESTINATION exotendon/share/data
        COMPONENT python)
