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
# One job per file under src/; a new part is a new file, picked up here.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
nanobind_add_module(_core NB_STATIC ${CORE_SOURCES})
target_include_directories(_core PRIVATE src)
target_link_libraries(_core PRIVATE pinocchio::pinocchio_default pinocchio::pinocchio_parsers)

# The wheel's libpinocchio is found through the runpath, relative to where _core lands:
# site-packages/stickinsect/sim/core/ -> site-packages/cmeel.prefix/lib.
set_target_properties(_core PROPERTIES INSTALL_RPATH "$ORIGIN/../../../cmeel.prefix/lib")
install(TARGETS _core LIBRARY DESTINATION stickinsect/sim/core)
