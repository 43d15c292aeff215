# The install-and-consume test (ctest Install.ConsumeExample, label "install"; cmake/Install.cmake).
#
#   1. cmake --install of the current build into a scratch prefix (WORK_DIR/prefix);
#   2. the layout: headers (every src/exotendon/**/*.h), library, program, models, data, script,
#      package files; the exported targets mention neither the source nor the build tree nor
#      build-only dependencies;
#   3. examples/ configured in a fresh build folder (same generator and compiler, Release,
#      CMAKE_PREFIX_PATH = the prefix only), built, and its compile commands checked: CMake's
#      -DNDEBUG is there and the package's -UNDEBUG comes after it;
#   4. the examples run from another folder with EXOTENDON_HOME unset: the sweep prints the
#      sweet spot, the custom Simbody force element gives k·θ;
#   5. the installed program runs `info` and `sweep` from that folder: it reads the installed
#      model and stride, and prints the same sweet spot as the example.
#
# Arguments: BUILD_DIR, SOURCE_DIR, WORK_DIR, GENERATOR, MAKE_PROGRAM, CXX_COMPILER, EXTRA_FLAGS.
cmake_minimum_required(VERSION 3.24)

foreach(var BUILD_DIR SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER)
    if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
        message(FATAL_ERROR "install_test.cmake: -D${var}=... is required")
    endif()
endforeach()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
set(example_build "${WORK_DIR}/example-build")
set(run_dir "${WORK_DIR}/elsewhere")
file(MAKE_DIRECTORY "${prefix}" "${run_dir}")
file(REAL_PATH "${prefix}" prefix_real)
# the two as regular expressions (the paths may hold '.', '+', ...)
string(REGEX REPLACE "([][+.*()^$?|\\])" "\\\\\\1" prefix_re "${prefix}")
string(REGEX REPLACE "([][+.*()^$?|\\])" "\\\\\\1" prefix_real_re "${prefix_real}")
unset(ENV{EXOTENDON_HOME})  # the installed files must be found without it

# run(<name> <output-var> COMMAND ...): runs in run_dir, fails the test on a non-zero exit.
function(run name out_var)
    execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${run_dir}" TIMEOUT 400
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "${name} failed (${rc}):\n${ARGN}\n--- stdout\n${out}\n--- stderr\n${err}")
    endif()
    message(STATUS "${name}: ok")
    set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

# expect_match(<name> <text> <regex> [<var>]): fails unless text matches; <var> = group 2.
function(expect_match name text regex)
    if(NOT text MATCHES "${regex}")
        message(FATAL_ERROR "${name}: expected a match of\n  ${regex}\nin\n${text}")
    endif()
    if(ARGC GREATER 3)
        set(${ARGV3} "${CMAKE_MATCH_2}" PARENT_SCOPE)
    endif()
endfunction()

# 1. install
run("cmake --install" out "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")

# 2. layout
file(GLOB_RECURSE headers RELATIVE "${SOURCE_DIR}/src" "${SOURCE_DIR}/src/exotendon/*.h")
set(expected bin/exotendon share/exotendon/models/baseline.json
    share/exotendon/models/default_stride_calibrated.json
    share/exotendon/data/default_stride.csv include/exotendon/exotendon.h)
foreach(h IN LISTS headers)
    list(APPEND expected "include/${h}")
endforeach()
if(EXISTS "${SOURCE_DIR}/scripts/plot_sweep.py")
    list(APPEND expected share/exotendon/scripts/plot_sweep.py)
endif()
foreach(f IN LISTS expected)
    if(NOT EXISTS "${prefix}/${f}")
        message(FATAL_ERROR "not installed: ${prefix}/${f}")
    endif()
endforeach()
file(GLOB_RECURSE libs "${prefix}/lib*/libexotendon.*")
file(GLOB_RECURSE configs "${prefix}/lib*/cmake/exotendon/exotendonConfig.cmake")
file(GLOB_RECURSE target_files "${prefix}/lib*/cmake/exotendon/exotendonTargets*.cmake")
if(NOT libs OR NOT configs OR NOT target_files)
    message(FATAL_ERROR "library or package files missing under ${prefix}/lib*: "
                        "'${libs}' '${configs}' '${target_files}'")
endif()
foreach(f IN LISTS target_files)
    file(READ "${f}" text)
    foreach(leak "${SOURCE_DIR}" "${BUILD_DIR}" "EXOTENDON_SOURCE_DIR" "exotendon_warnings"
                 "nlohmann")
        string(FIND "${text}" "${leak}" at)
        if(NOT at EQUAL -1)
            message(FATAL_ERROR "${f} mentions '${leak}': it must not reach consumers")
        endif()
    endforeach()
endforeach()
message(STATUS "install layout: ok (${prefix})")

# 3. the downstream project, fresh build folder, Release, only the scratch prefix to search
set(configure_args -S "${SOURCE_DIR}/examples" -B "${example_build}" -G "${GENERATOR}"
    "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" -DCMAKE_BUILD_TYPE=Release
    "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON
    -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)
if(MAKE_PROGRAM)
    list(APPEND configure_args "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()
# the examples are held to the project's zero-warning rule
list(APPEND configure_args "-DCMAKE_CXX_FLAGS=-Wall -Wextra -Wpedantic -Werror ${EXTRA_FLAGS}")
if(EXTRA_FLAGS)
    list(APPEND configure_args "-DCMAKE_EXE_LINKER_FLAGS=${EXTRA_FLAGS}")
endif()
run("configure examples" out "${CMAKE_COMMAND}" ${configure_args})
expect_match("find_package(exotendon)" "${out}" "exotendon [0-9.]+: ${prefix_re}/")
run("build examples" out "${CMAKE_COMMAND}" --build "${example_build}" --parallel 2)

file(READ "${example_build}/compile_commands.json" commands)
string(JSON count LENGTH "${commands}")
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
    string(JSON command GET "${commands}" ${i} command)
    string(FIND "${command}" "-DNDEBUG" define_at REVERSE)
    string(FIND "${command}" "-UNDEBUG" undefine_at REVERSE)
    if(define_at EQUAL -1 OR undefine_at LESS define_at)
        message(FATAL_ERROR "the example must be compiled with Release's -DNDEBUG followed by "
                            "the package's -UNDEBUG:\n${command}")
    endif()
endforeach()
message(STATUS "NDEBUG rule carried to the consumer: ok")

# 4. the examples, run from elsewhere
run("sweep_default_stride" example_out "${example_build}/sweep_default_stride")
expect_match("sweep_default_stride" "${example_out}"
             "model: [^\n]*\\(${prefix_re}/share/exotendon/models/default_stride_calibrated.json\\)")
expect_match("sweep_default_stride" "${example_out}" "(^|\n)(sweet spot: k = [^\n]*)"
             example_sweet_spot)
message(STATUS "example: ${example_sweet_spot}")
run("custom_force" out "${example_build}/custom_force")
expect_match("custom_force" "${out}" "custom force: ok")
run("embed_elements" out "${example_build}/embed_elements")
expect_match("embed_elements" "${out}" "embedded elements: ok")
message(STATUS "embed_elements: ${out}")

# 5. the installed program, from elsewhere, without EXOTENDON_HOME
run("exotendon info" out "${prefix}/bin/exotendon" info)
expect_match("exotendon info" "${out}"
             "model: [^\n]*\\(${prefix_real_re}/share/exotendon/models/default_stride_calibrated.json\\)")
expect_match("exotendon info" "${out}" "default stride")
run("exotendon sweep" out "${prefix}/bin/exotendon" sweep --out "${run_dir}/results")
foreach(f summary.csv strides.csv summary.json)
    if(NOT EXISTS "${run_dir}/results/${f}")
        message(FATAL_ERROR "exotendon sweep wrote no ${run_dir}/results/${f}:\n${out}")
    endif()
endforeach()
expect_match("exotendon sweep" "${out}" "(^|\n)(sweet spot: k = [^\n]*)" program_sweet_spot)
if(NOT program_sweet_spot STREQUAL example_sweet_spot)
    message(FATAL_ERROR "the example and the program disagree:\n  example: ${example_sweet_spot}"
                        "\n  program: ${program_sweet_spot}")
endif()
message(STATUS "installed program: ${program_sweet_spot}")
