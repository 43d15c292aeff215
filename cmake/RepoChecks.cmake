# Checks of the repository itself (issue 12), run by ctest with the rest of the suite:
#   Docs.LinksAndSections — every link of the documents resolves inside the repository and every
#     "§N"/"§N.M" cited exists in docs/model.md (scripts/check_docs.py);
#   Docs.LayersIncludeWhatTheArchitectureAllows — every #include "exotendon/<layer>/..." of a
#     layer is one the table of docs/architecture.md allows (scripts/check_layers.py);
#   Errors.LibraryThrowsItsOwnErrors — no `throw std::` in src/ but the std::logic_error of an
#     internal invariant that scripts/check_throws.py allows (issue 30);
#   Data.UnlicensedTestsSkipWithoutTheData — every test of tests/unlicensed_tests.txt exists and,
#     without the unlicensed data, skips naming the missing file (scripts/check_unlicensed_skips.py).
#   Docs.CliReferenceIsCurrent — docs/cli.md is what the program's --help prints
#     (scripts/make_cli_doc.py --check);
#   Mutants.ListIsCurrent — every mutant of scripts/mutants.txt is well formed and its original
#     text still occurs exactly once in its file (scripts/mutants.sh --check; the mutation check
#     itself, which builds each mutant, is run by .ci/run).
# The other direction (no test outside the list skips without the data) needs a whole run from a
# bare copy of the repository: .ci/run does it.
if(NOT EXOTENDON_BUILD_TESTS)
    return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Docs.LinksAndSections
         COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/check_docs.py"
                 "${PROJECT_SOURCE_DIR}")
set_tests_properties(Docs.LinksAndSections PROPERTIES LABELS "docs" TIMEOUT 60)
add_test(NAME Docs.LayersIncludeWhatTheArchitectureAllows
         COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/check_layers.py"
                 "${PROJECT_SOURCE_DIR}")
set_tests_properties(Docs.LayersIncludeWhatTheArchitectureAllows PROPERTIES LABELS "docs" TIMEOUT 60)
add_test(NAME Errors.LibraryThrowsItsOwnErrors
         COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/check_throws.py"
                 "${PROJECT_SOURCE_DIR}")
set_tests_properties(Errors.LibraryThrowsItsOwnErrors PROPERTIES LABELS "docs" TIMEOUT 60)
add_test(NAME Docs.CliReferenceIsCurrent
         COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/make_cli_doc.py"
                 "$<TARGET_FILE:exotendon_app>" --check)
set_tests_properties(Docs.CliReferenceIsCurrent PROPERTIES LABELS "docs" TIMEOUT 60)
add_test(NAME Data.UnlicensedTestsSkipWithoutTheData
         COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/check_unlicensed_skips.py"
                 listed --gtest "$<TARGET_FILE:exotendon_tests>"
                 --list "${PROJECT_SOURCE_DIR}/tests/unlicensed_tests.txt")
set_tests_properties(Data.UnlicensedTestsSkipWithoutTheData PROPERTIES LABELS "data" TIMEOUT 300)
add_test(NAME Mutants.ListIsCurrent
         COMMAND "${CMAKE_COMMAND}" -E env "EXOTENDON_PYTHON=${Python3_EXECUTABLE}"
                 bash "${PROJECT_SOURCE_DIR}/scripts/mutants.sh" --check)
set_tests_properties(Mutants.ListIsCurrent PROPERTIES LABELS "mutants" TIMEOUT 60)
