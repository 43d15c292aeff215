# Fuzzing (SPEC-independent robustness, issue 6).
#
# Always: the fuzz harness (fuzz/FuzzHarness.cpp) is compiled into exotendon_tests, whose
# FuzzRegressions tests replay every input kept in fuzz/regressions/<target>/ and the seed corpora
# fuzz/corpus/<target>/ through the same entry points as the fuzzers.
#
# -DEXOTENDON_FUZZ=ON (clang only; Debian 12's clang 14 ships libFuzzer): the libFuzzer targets
# fuzz_table, fuzz_model and fuzz_options, built with -fsanitize=fuzzer,address,undefined from the
# io/ sources they exercise (no Simbody needed). scripts/fuzz.sh configures, builds and runs them.

option(EXOTENDON_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

if(TARGET exotendon_tests)
    target_sources(exotendon_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz/FuzzHarness.cpp)
    target_include_directories(exotendon_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
endif()

if(EXOTENDON_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "EXOTENDON_FUZZ needs clang (libFuzzer): configure with "
                            "-DCMAKE_CXX_COMPILER=clang++, or run scripts/fuzz.sh")
    endif()
    set(EXOTENDON_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
                             -fno-omit-frame-pointer -g)
    add_library(exotendon_fuzz_io OBJECT
        ${PROJECT_SOURCE_DIR}/src/exotendon/io/Table.cpp
        ${PROJECT_SOURCE_DIR}/src/exotendon/io/CsvFile.cpp
        ${PROJECT_SOURCE_DIR}/src/exotendon/io/StorageFile.cpp
        ${PROJECT_SOURCE_DIR}/src/exotendon/io/ModelFile.cpp
        ${PROJECT_SOURCE_DIR}/src/exotendon/io/OptionParsing.cpp
        ${PROJECT_SOURCE_DIR}/fuzz/FuzzHarness.cpp)
    target_include_directories(exotendon_fuzz_io PUBLIC ${PROJECT_SOURCE_DIR}/src
                               ${PROJECT_SOURCE_DIR}/fuzz)
    target_compile_options(exotendon_fuzz_io PRIVATE -fsanitize=fuzzer-no-link
                           ${EXOTENDON_FUZZ_FLAGS})
    target_link_libraries(exotendon_fuzz_io PRIVATE nlohmann_json::nlohmann_json
                          exotendon_warnings)
    foreach(name table model options)
        add_executable(fuzz_${name} ${PROJECT_SOURCE_DIR}/fuzz/fuzz_${name}.cpp
                                    $<TARGET_OBJECTS:exotendon_fuzz_io>)
        target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
        target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${EXOTENDON_FUZZ_FLAGS})
        target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${EXOTENDON_FUZZ_FLAGS})
        target_link_libraries(fuzz_${name} PRIVATE nlohmann_json::nlohmann_json
                              exotendon_warnings)
    endforeach()
endif()
