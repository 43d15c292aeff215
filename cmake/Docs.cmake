# The API reference: `cmake --build <build> --target doc` runs Doxygen (Debian: apt-get install
# doxygen) on the public headers with docs/overview.md as main page, into <build>/docs/html.
# Optional: without doxygen there is no `doc` target (and no Docs.Build test).
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
    set(EXOTENDON_DOC_OUTPUT "${PROJECT_BINARY_DIR}/docs")
    file(MAKE_DIRECTORY "${EXOTENDON_DOC_OUTPUT}")
    configure_file("${PROJECT_SOURCE_DIR}/docs/Doxyfile.in" "${PROJECT_BINARY_DIR}/Doxyfile" @ONLY)
    file(GLOB_RECURSE _exotendon_doc_inputs CONFIGURE_DEPENDS
         "${PROJECT_SOURCE_DIR}/src/exotendon/*.h")
    add_custom_command(OUTPUT "${EXOTENDON_DOC_OUTPUT}/html/index.html"
        COMMAND Doxygen::doxygen "${PROJECT_BINARY_DIR}/Doxyfile"
        DEPENDS "${PROJECT_BINARY_DIR}/Doxyfile" "${PROJECT_SOURCE_DIR}/docs/overview.md"
                ${_exotendon_doc_inputs}
        WORKING_DIRECTORY "${PROJECT_BINARY_DIR}"
        COMMENT "Doxygen: API reference in ${EXOTENDON_DOC_OUTPUT}/html (warnings: warnings.log)"
        VERBATIM)
    add_custom_target(doc DEPENDS "${EXOTENDON_DOC_OUTPUT}/html/index.html")
    if(EXOTENDON_BUILD_TESTS)
        add_test(NAME Docs.Build
                 COMMAND "${CMAKE_COMMAND}" --build "${PROJECT_BINARY_DIR}" --target doc)
        set_tests_properties(Docs.Build PROPERTIES LABELS "docs" TIMEOUT 300
                             RESOURCE_LOCK exotendon_build_dir)
    endif()
else()
    message(STATUS "doxygen not found: no `doc` target (apt-get install doxygen)")
endif()
