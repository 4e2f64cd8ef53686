# The Python module `swimbench` (pybind11): importable from build/<preset>/python, installed
# with `cmake --install` into the interpreter's dist-packages under the prefix.
# Debian's interpreter, not one earlier on PATH (pyenv): its NumPy and pandas are the ones the
# module and its tests use.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "swimbench: no Python module (needs python3-dev and pybind11-dev)")
  return()
endif()

# NO_EXTRAS: no link-time optimisation or stripping (a quicker build, a debuggable module).
pybind11_add_module(swimbench_python MODULE NO_EXTRAS
  src/module.cpp
  src/py_json.cpp
  src/gait_functions.cpp
  src/optimize_function.cpp
  src/experiment_functions.cpp
  # The trial store's reader, compiled in rather than linking the bench's static libraries.
  ${PROJECT_SOURCE_DIR}/bench/src/trial/trial_store.cpp
)
set_target_properties(swimbench_python PROPERTIES OUTPUT_NAME swimbench
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_include_directories(swimbench_python PRIVATE ${PROJECT_SOURCE_DIR}/bench/include)
target_compile_definitions(swimbench_python PRIVATE SWIMBENCH_VERSION="${PROJECT_VERSION}")
target_link_libraries(swimbench_python PRIVATE swimbench::optimizer PkgConfig::SQLITE3
                                               swimbench_flags)
set(SWIMBENCH_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "where `cmake --install` puts the module, under the prefix")
install(TARGETS swimbench_python LIBRARY DESTINATION ${SWIMBENCH_PYTHON_INSTALL_DIR}
        COMPONENT python)
set(SWIMBENCH_PYTHON_MODULE_DIR ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
set(SWIMBENCH_PYTHON ${Python_EXECUTABLE} PARENT_SCOPE)
