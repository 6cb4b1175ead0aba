# The compiled core: the whole walking step in C++17 on Pinocchio's C++ library, bound with
# nanobind, built by scikit-build-core inside `pip install` (see ../../pyproject.toml).
cmake_minimum_required(VERSION 3.22...3.31)
project(stickinsect_core LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module)

# The pin wheel's libpinocchio and its headers live in the cmeel prefix of site-packages;
# `python -m cmeel cmake` prints that prefix (a `:`-separated list) for CMAKE_PREFIX_PATH.
execute_process(COMMAND "${Python_EXECUTABLE}" -m cmeel cmake
                OUTPUT_VARIABLE CMEEL_PREFIX OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
string(REPLACE ":" ";" CMEEL_PREFIX "${CMEEL_PREFIX}")
list(PREPEND CMAKE_PREFIX_PATH ${CMEEL_PREFIX})
execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                OUTPUT_VARIABLE nanobind_ROOT OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)

find_package(pinocchio 4.1 REQUIRED)
find_package(nanobind CONFIG REQUIRED)

# No -march=native: it changes Eigen's alignment, and Model/Data would no longer match the
# wheel's library (compiled-core notes, pitfall 2).
# One job per file under src/, in folders that mirror the package (src/control/footpath.cpp is
# control/footpath.py's twin; bind/ holds the bindings, common/ what every part shares); a new
# part is a new file, picked up here. Includes are written from src/: "control/footpath.hpp".
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
# NOMINSIZE: nanobind would add -Os after -O3, which halves the speed of the Eigen code.
nanobind_add_module(_core NB_STATIC NOMINSIZE ${CORE_SOURCES})
target_include_directories(_core PRIVATE src)
# Our code compiles clean of these warnings; CI's build turns them into errors
# (.ci/run sets STICKINSECT_WERROR=ON through SKBUILD_CMAKE_DEFINE), a local build only shows them.
# nanobind's, Eigen's and Pinocchio's headers are system includes, so their warnings stay out.
option(STICKINSECT_WERROR "Treat the core's compiler warnings as errors" OFF)
set(CORE_WARNINGS -Wall -Wextra -Wshadow)
if(STICKINSECT_WERROR)
  list(APPEND CORE_WARNINGS -Werror)
endif()
target_compile_options(_core PRIVATE ${CORE_WARNINGS})
# nanobind's headers come through its static library target: marked SYSTEM so that its own
# -Wshadow findings are not ours.
set_target_properties(nanobind-static PROPERTIES SYSTEM ON)
target_link_libraries(_core PRIVATE pinocchio::pinocchio_default pinocchio::pinocchio_parsers)

# OSQP, the QP solver of the reference (control/forces/qp.py), compiled from the C sources the osqp
# wheel ships for code generation (osqp/codegen/codegen_src), plus the parts those omit (polishing,
# AMD) from the same OSQP release (third_party/osqp/README.md): the same solver, the same iterates.
# The package is located without importing it (that would need numpy and scipy at configure time).
enable_language(C)
execute_process(
  COMMAND "${Python_EXECUTABLE}" -c
          "import importlib.util, os; print(os.path.join(importlib.util.find_spec('osqp').submodule_search_locations[0], 'codegen', 'codegen_src'))"
  OUTPUT_VARIABLE OSQP_CODEGEN_SRC OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
set(OSQP_EXTRA "${CMAKE_CURRENT_SOURCE_DIR}/third_party/osqp")
file(STRINGS "${OSQP_EXTRA}/codegen_src.sha256" OSQP_SUMS)
foreach(line IN LISTS OSQP_SUMS)
  string(REGEX MATCH "^([0-9a-f]+)  (.+)$" _ "${line}")
  set(osqp_file "${OSQP_CODEGEN_SRC}/${CMAKE_MATCH_2}")
  if(NOT EXISTS "${osqp_file}")
    message(FATAL_ERROR "OSQP source ${osqp_file} missing: the osqp wheel is not the one of third_party/osqp")
  endif()
  file(SHA256 "${osqp_file}" osqp_sum)
  if(NOT osqp_sum STREQUAL CMAKE_MATCH_1)
    message(FATAL_ERROR "OSQP source ${osqp_file} differs from OSQP 1.0.0's (third_party/osqp/codegen_src.sha256)")
  endif()
endforeach()
file(GLOB OSQP_SOURCES "${OSQP_CODEGEN_SRC}/src/*.c" "${OSQP_EXTRA}/src/*.c" "${OSQP_EXTRA}/amd/src/*.c")
add_library(osqp_core STATIC ${OSQP_SOURCES})
target_include_directories(osqp_core PUBLIC "${OSQP_EXTRA}" "${OSQP_CODEGEN_SRC}/inc/public"
                           PRIVATE "${OSQP_CODEGEN_SRC}/inc/private" "${OSQP_EXTRA}/include" "${OSQP_EXTRA}/amd/include")
# Hidden: the osqp wheel's extension, loaded in the same process, has the same symbols.
set_target_properties(osqp_core PROPERTIES C_STANDARD 99 POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
target_link_libraries(osqp_core PRIVATE m)
target_link_libraries(_core PRIVATE osqp_core)

# The wheel's libpinocchio is found through the runpath, relative to where _core lands:
# site-packages/stickinsect/sim/core/ -> site-packages/cmeel.prefix/lib.
set_target_properties(_core PROPERTIES INSTALL_RPATH "$ORIGIN/../../../cmeel.prefix/lib")
install(TARGETS _core LIBRARY DESTINATION stickinsect/sim/core)

# Type stubs (_core.pyi) for the type checker (.ci/check runs mypy on them with the package) and
# for editors: nanobind's stubgen imports the module from the build tree (whose runpath finds
# libpinocchio) and writes the signatures and docstrings of the bindings; installed beside _core.
nanobind_add_stub(_core_stub MODULE _core OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/_core.pyi"
                  PYTHON_PATH $<TARGET_FILE_DIR:_core> DEPENDS _core)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/_core.pyi" DESTINATION stickinsect/sim/core)

# The C++ unit tests (tests/: doctest, third_party/doctest), for what Python cannot reach cheaply:
# the contact solve's active set, the settings structs' defaults, the allocations of a walk's
# steps. Off in `pip install`; .ci/run configures a build of its own with the option on and runs
# CTest there. The parts are compiled again, without the bindings, into a static library.
option(STICKINSECT_UNIT_TESTS "Build the core's C++ unit tests (CTest)" OFF)
if(STICKINSECT_UNIT_TESTS)
  file(GLOB_RECURSE BIND_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/bind/*.cpp")
  set(PART_SOURCES ${CORE_SOURCES})
  list(REMOVE_ITEM PART_SOURCES ${BIND_SOURCES})
  add_library(core_parts STATIC ${PART_SOURCES})
  target_include_directories(core_parts PUBLIC src)
  target_compile_options(core_parts PRIVATE ${CORE_WARNINGS})
  target_link_libraries(core_parts PUBLIC pinocchio::pinocchio_default pinocchio::pinocchio_parsers osqp_core)
  file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp")
  add_executable(core_unit_tests ${UNIT_TEST_SOURCES})
  target_include_directories(core_unit_tests SYSTEM PRIVATE third_party/doctest)
  target_compile_options(core_unit_tests PRIVATE ${CORE_WARNINGS})
  target_compile_definitions(core_unit_tests PRIVATE
                             STICKINSECT_URDF="${CMAKE_CURRENT_SOURCE_DIR}/../../urdf/stick_insect.urdf")
  target_link_libraries(core_unit_tests PRIVATE core_parts)
  enable_testing()
  add_test(NAME core_unit_tests COMMAND core_unit_tests)
endif()
