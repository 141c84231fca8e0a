# SWARMSIM_WITH_PYTHON: the pybind11 module `swarmsim` (python/, docs/python.md), on when pybind11
# and numpy are found for the interpreter it is built for: SWARMSIM_PYTHON_EXECUTABLE, by default
# Debian's /usr/bin/python3 (the one Debian's python3-numpy serves; a pyenv or venv python3 first
# on PATH cannot import it).
set(SWARMSIM_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
    "Python interpreter the swarmsim module is built, tested and installed for")
set(_swarmsim_python_ok FALSE)
if(SWARMSIM_SANITIZE)
  # The interpreter does not load the ASan runtime first, so a sanitized module cannot be
  # imported: the sanitizer build (scripts/sanitize.sh) leaves the module out.
  set(SWARMSIM_WITH_PYTHON OFF CACHE BOOL "Python module swarmsim (pybind11, numpy)" FORCE)
  message(STATUS "swarmsim: Python module off under SWARMSIM_SANITIZE (python3 cannot load an ASan module)")
  return()
endif()
if(EXISTS "${SWARMSIM_PYTHON_EXECUTABLE}")
  # pybind11's own config finds Python from PYTHON_EXECUTABLE (FindPythonLibsNew).
  set(PYTHON_EXECUTABLE "${SWARMSIM_PYTHON_EXECUTABLE}" CACHE FILEPATH "" FORCE)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(pybind11_FOUND)
    execute_process(COMMAND "${SWARMSIM_PYTHON_EXECUTABLE}" -c "import numpy"
                    RESULT_VARIABLE _swarmsim_numpy OUTPUT_QUIET ERROR_QUIET)
    if(_swarmsim_numpy EQUAL 0)
      set(_swarmsim_python_ok TRUE)
    endif()
  endif()
endif()
option(SWARMSIM_WITH_PYTHON "Python module swarmsim (pybind11, numpy)" ${_swarmsim_python_ok})
if(SWARMSIM_WITH_PYTHON AND NOT _swarmsim_python_ok)
  message(FATAL_ERROR "swarmsim: SWARMSIM_WITH_PYTHON is ON but pybind11 or numpy is missing for "
                      "${SWARMSIM_PYTHON_EXECUTABLE} (apt-get install pybind11-dev python3-dev python3-numpy)")
endif()
if(SWARMSIM_WITH_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  execute_process(COMMAND "${SWARMSIM_PYTHON_EXECUTABLE}" -c
                          "import sys; print('%d.%d' % sys.version_info[:2])"
                  OUTPUT_VARIABLE SWARMSIM_PYTHON_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE)
  message(STATUS "swarmsim: Python module for ${SWARMSIM_PYTHON_EXECUTABLE} (Python ${SWARMSIM_PYTHON_VERSION})")
  find_program(_swarmsim_path_python3 python3 NO_CACHE)
  if(_swarmsim_path_python3)
    execute_process(COMMAND "${_swarmsim_path_python3}" -c "import sys; print(sys.executable)"
                    OUTPUT_VARIABLE _swarmsim_path_exe OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    file(REAL_PATH "${SWARMSIM_PYTHON_EXECUTABLE}" _swarmsim_real_built)
    if(_swarmsim_path_exe)
      file(REAL_PATH "${_swarmsim_path_exe}" _swarmsim_real_path)
    endif()
    if(NOT _swarmsim_real_path STREQUAL _swarmsim_real_built)
      message(STATUS "swarmsim: warning: the python3 on PATH (${_swarmsim_path_exe}) is not ${SWARMSIM_PYTHON_EXECUTABLE}: run the module with ${SWARMSIM_PYTHON_EXECUTABLE}")
    endif()
  endif()
else()
  message(STATUS "swarmsim: Python module off (apt-get install pybind11-dev python3-dev python3-numpy)")
endif()
