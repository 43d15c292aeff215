# The install-and-consume test (ctest Install.ConsumeExample, label "install"; cmake/Install.cmake).
#
#   1. cmake --install of the current build into a scratch prefix (WORK_DIR/prefix);
#   2. the layout: the public headers (every src/exotendon/**/*.h without `/// @internal`) and
#      none of the internal ones, library, program, models, data, scripts, documents, package
#      files; the exported targets mention neither the source nor the build tree nor build-only
#      dependencies, and neither the installed library nor the program holds a build path;
#   3. the prefix copied to a fresh one elsewhere (a relocated install); from here on every
#      command runs in a private mount namespace (unshare) where the build tree, the source tree
#      and nlohmann/json and CLI11 (headers and CMake packages) are hidden under empty folders;
#   4. examples/ (copied out of the source tree) configured in a fresh build folder (same
#      generator and compiler, Release, CMAKE_PREFIX_PATH = the relocated prefix only), built,
#      and its compile commands checked: CMake's -DNDEBUG is there everywhere, the façade's
#      consumer keeps it, the Simbody embedders (exotendon::simbody) have -UNDEBUG after it;
#   5. every installed header compiled alone as C++17 (with -UNDEBUG, exotendon::simbody) and
#      <exotendon/api.h> alone as C++20 (exotendon::exotendon), warnings as errors;
#   6. the examples run from another folder with EXOTENDON_HOME unset: the sweep prints the
#      sweet spot, the custom Simbody force element gives k·θ;
#   7. the installed program runs `info` and `sweep` from that folder: it reads the relocated
#      prefix's model and stride, and prints the same sweet spot as the example.
# Without unshare (no user namespaces) step 3 hides nothing and says so; the rest still runs.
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
# outside both trees, which are hidden from step 3 on
if(DEFINED ENV{TMPDIR} AND IS_DIRECTORY "$ENV{TMPDIR}")
    set(scratch "$ENV{TMPDIR}")
else()
    set(scratch "/tmp")
endif()
string(MD5 build_hash "${BUILD_DIR}")
set(outside "${scratch}/exotendon-install-test-${build_hash}")
file(REMOVE_RECURSE "${outside}")
set(moved "${outside}/prefix")
set(example_source "${outside}/examples")
set(example_build "${outside}/example-build")
set(header_source "${outside}/header-check")
set(header_build "${outside}/header-check-build")
set(run_dir "${outside}/elsewhere")
file(MAKE_DIRECTORY "${prefix}" "${run_dir}")
unset(ENV{EXOTENDON_HOME})  # the installed files must be found without it

# regex(<var> <path>): <path> as a regular expression (paths may hold '.', '+', ...)
function(regex var path)
    string(REGEX REPLACE "([][+.*()^$?|\\])" "\\\\\\1" out "${path}")
    set(${var} "${out}" PARENT_SCOPE)
endfunction()

# The hiding: each command of steps 4-7 runs as `unshare -r -m sh -c '<mounts>; exec "$@"'`.
set(hide "")
# run(<name> <output-var> COMMAND ...): runs in run_dir (behind ${hide}), fails the test on a
# non-zero exit.
function(run name out_var)
    execute_process(COMMAND ${hide} ${ARGN} WORKING_DIRECTORY "${run_dir}" TIMEOUT 1200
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

# 2. layout: the public headers and none of the internal ones
file(GLOB_RECURSE headers RELATIVE "${SOURCE_DIR}/src" "${SOURCE_DIR}/src/exotendon/*.h")
set(expected bin/exotendon share/exotendon/models/baseline.json
    share/exotendon/models/default_stride_calibrated.json
    share/exotendon/data/default_stride.csv include/exotendon/exotendon.h
    include/exotendon/api.h share/doc/exotendon/library.md share/doc/exotendon/model.md)
set(internal_count 0)
foreach(h IN LISTS headers)
    file(STRINGS "${SOURCE_DIR}/src/${h}" internal REGEX "^/// @internal")
    if(internal)
        math(EXPR internal_count "${internal_count} + 1")
        if(EXISTS "${prefix}/include/${h}")
            message(FATAL_ERROR "internal header installed: ${prefix}/include/${h}")
        endif()
    else()
        list(APPEND expected "include/${h}")
    endif()
endforeach()
if(internal_count EQUAL 0)
    message(FATAL_ERROR "no header is marked `/// @internal` (io/StrictJson.h should be)")
endif()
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
                 "nlohmann" "CLI11")
        string(FIND "${text}" "${leak}" at)
        if(NOT at EQUAL -1)
            message(FATAL_ERROR "${f} mentions '${leak}': it must not reach consumers")
        endif()
    endforeach()
endforeach()
regex(source_re "${SOURCE_DIR}")
regex(build_re "${BUILD_DIR}")
# A sanitized build (scripts/sanitize.sh, never installed for use) is exempt: AddressSanitizer
# records each global's source file as the compiler saw it, which -ffile-prefix-map does not map.
set(path_checked_binaries "${libs};${prefix}/bin/exotendon")
if(SANITIZED)
    message(STATUS "sanitized build: the binaries' build-path check is left to the plain build")
    set(path_checked_binaries "")
endif()
foreach(f IN LISTS path_checked_binaries)
    file(STRINGS "${f}" leaks REGEX "${source_re}|${build_re}")
    if(leaks)
        message(FATAL_ERROR "${f} holds a build path: ${leaks}")
    endif()
endforeach()
message(STATUS "install layout: ok (${prefix}; ${internal_count} internal headers not installed)")

# 3. a relocated install, the trees and the build-only dependencies hidden
file(COPY "${prefix}/" DESTINATION "${moved}" USE_SOURCE_PERMISSIONS)
file(REMOVE_RECURSE "${prefix}")
file(COPY "${SOURCE_DIR}/examples/" DESTINATION "${example_source}")
file(REAL_PATH "${moved}" moved_real)
regex(moved_re "${moved}")
regex(moved_real_re "${moved_real}")
set(mounts "")
foreach(dir "${BUILD_DIR}" "${SOURCE_DIR}" /usr/include/nlohmann /usr/share/cmake/nlohmann_json
            /usr/lib/cmake/nlohmann_json /usr/include/CLI /usr/share/cmake/CLI11
            /usr/lib/cmake/CLI11)
    if(IS_DIRECTORY "${dir}")
        string(APPEND mounts "mount -t tmpfs none '${dir}' && ")
    endif()
endforeach()
find_program(UNSHARE unshare)
if(UNSHARE)
    execute_process(COMMAND "${UNSHARE}" -r -m sh -c "${mounts} test ! -e '${SOURCE_DIR}/models'"
                    RESULT_VARIABLE unshare_rc OUTPUT_QUIET ERROR_QUIET)
endif()
if(UNSHARE AND unshare_rc EQUAL 0)
    set(hide "${UNSHARE}" -r -m sh -c "${mounts} exec \"$@\"" hide)
    message(STATUS "hidden from here on: the build tree, the source tree, nlohmann/json, CLI11")
else()
    message(WARNING "unshare -r -m is not available: the trees and nlohmann are not hidden")
endif()

# 4. the downstream project, fresh build folder, Release, only the relocated prefix to search
set(common_args -G "${GENERATOR}" "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${moved}"
    -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON -DCMAKE_EXPORT_COMPILE_COMMANDS=ON
    -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON)
if(MAKE_PROGRAM)
    list(APPEND common_args "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()
# the examples are held to the project's zero-warning rule
list(APPEND common_args "-DCMAKE_CXX_FLAGS=-Wall -Wextra -Wpedantic -Werror ${EXTRA_FLAGS}")
if(EXTRA_FLAGS)
    list(APPEND common_args "-DCMAKE_EXE_LINKER_FLAGS=${EXTRA_FLAGS}")
endif()
run("configure examples" out "${CMAKE_COMMAND}" -S "${example_source}" -B "${example_build}"
    ${common_args})
expect_match("find_package(exotendon)" "${out}" "exotendon [0-9.]+: ${moved_re}/")
run("build examples" out "${CMAKE_COMMAND}" --build "${example_build}" --parallel 2)

# -DNDEBUG everywhere; -UNDEBUG after it exactly in the Simbody embedders' files
set(facade_consumers library_consumer.cpp)
file(READ "${example_build}/compile_commands.json" commands)
string(JSON count LENGTH "${commands}")
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
    string(JSON command GET "${commands}" ${i} command)
    string(JSON file GET "${commands}" ${i} file)
    get_filename_component(name "${file}" NAME)
    string(FIND "${command}" "-DNDEBUG" define_at REVERSE)
    string(FIND "${command}" "-UNDEBUG" undefine_at REVERSE)
    if(define_at EQUAL -1)
        message(FATAL_ERROR "Release's -DNDEBUG is missing:\n${command}")
    endif()
    if(name IN_LIST facade_consumers AND NOT undefine_at EQUAL -1)
        message(FATAL_ERROR "a consumer of the façade must keep NDEBUG:\n${command}")
    endif()
    if(NOT name IN_LIST facade_consumers AND undefine_at LESS define_at)
        message(FATAL_ERROR "a Simbody embedder (exotendon::simbody) must be compiled with "
                            "-DNDEBUG followed by -UNDEBUG:\n${command}")
    endif()
endforeach()
message(STATUS "NDEBUG rule: ok (the façade keeps NDEBUG, exotendon::simbody removes it)")

# 5. every installed header alone (C++17), the façade alone as C++20
file(GLOB_RECURSE installed_headers RELATIVE "${moved}/include" "${moved}/include/exotendon/*.h")
file(MAKE_DIRECTORY "${header_source}")
set(tus "")
foreach(h IN LISTS installed_headers)
    string(REGEX REPLACE "[/.]" "_" stem "${h}")
    file(WRITE "${header_source}/${stem}.cpp" "#include <${h}>\n#include <${h}>\n")
    list(APPEND tus "${stem}.cpp")
endforeach()
file(WRITE "${header_source}/api_cxx20.cpp" "#include <exotendon/api.h>\n")
file(WRITE "${header_source}/CMakeLists.txt"
"cmake_minimum_required(VERSION 3.24)
project(exotendon_header_check LANGUAGES CXX)
# compiling is the check: syntax only, an empty object for the build tool
set(CMAKE_CXX_COMPILE_OBJECT
    \"<CMAKE_CXX_COMPILER> <DEFINES> <INCLUDES> <FLAGS> -fsyntax-only <SOURCE> && touch <OBJECT>\")
find_package(exotendon 0.1 REQUIRED CONFIG)
add_library(each_header_cxx17 OBJECT ${tus})
target_link_libraries(each_header_cxx17 PRIVATE exotendon::simbody)
set_target_properties(each_header_cxx17 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
                      CXX_EXTENSIONS OFF)
add_library(api_cxx20 OBJECT api_cxx20.cpp)
target_link_libraries(api_cxx20 PRIVATE exotendon::exotendon)
set_target_properties(api_cxx20 PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON
                      CXX_EXTENSIONS OFF)
")
list(LENGTH tus header_count)
run("configure header check" out "${CMAKE_COMMAND}" -S "${header_source}" -B "${header_build}"
    ${common_args})
run("build header check" out "${CMAKE_COMMAND}" --build "${header_build}" --parallel 2)
file(READ "${header_build}/compile_commands.json" commands)
string(FIND "${commands}" "-std=c++20" cxx20_at)
if(cxx20_at EQUAL -1)
    message(FATAL_ERROR "api_cxx20.cpp was not compiled as C++20:\n${commands}")
endif()
message(STATUS "${header_count} installed headers compile alone (C++17), api.h as C++20: ok")

# 6. the examples, run from elsewhere
run("sweep_default_stride" example_out "${example_build}/sweep_default_stride")
expect_match("sweep_default_stride" "${example_out}"
             "model: [^\n]*\\(${moved_re}/share/exotendon/models/default_stride_calibrated.json\\)")
expect_match("sweep_default_stride" "${example_out}" "(^|\n)(sweet spot: k = [^\n]*)"
             example_sweet_spot)
message(STATUS "example: ${example_sweet_spot}")
run("library_consumer" out "${example_build}/library_consumer")
expect_match("library_consumer" "${out}" "(^|\n)(sweet spot: k = [^\n]*)" facade_sweet_spot)
expect_match("library_consumer" "${out}" "refused: arrays, column moment: has 1 values, time has 2")
expect_match("library_consumer" "${out}" "design map: 3 designs")
expect_match("library_consumer" "${out}" "refused: [^\n]*no_such_trial.csv: cannot open")
message(STATUS "library_consumer (api.h, C++20): ${facade_sweet_spot}")
run("custom_force" out "${example_build}/custom_force")
expect_match("custom_force" "${out}" "custom force: ok")
run("embed_elements" out "${example_build}/embed_elements")
expect_match("embed_elements" "${out}" "embedded elements: ok")
message(STATUS "embed_elements: ${out}")

# 7. the installed program, from elsewhere, without EXOTENDON_HOME
run("exotendon info" out "${moved}/bin/exotendon" info)
expect_match("exotendon info" "${out}"
             "model: [^\n]*\\(${moved_real_re}/share/exotendon/models/default_stride_calibrated.json\\)")
expect_match("exotendon info" "${out}" "default stride")
run("exotendon sweep" out "${moved}/bin/exotendon" sweep --out "${run_dir}/results")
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
file(REMOVE_RECURSE "${outside}")
