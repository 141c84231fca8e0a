# The Python module: swarmsim/ (pure Python, python/swarmsim/) and its extension swarmsim._core,
# put together in the build tree's python/ (PYTHONPATH=build/python) and installed into
# SWARMSIM_PYTHON_INSTALL_DIR (docs/python.md).
pybind11_add_module(swarmsim_python MODULE module.cpp)
set_target_properties(swarmsim_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/swarmsim)
target_link_libraries(swarmsim_python PRIVATE swarmsim_planners swarmsim_fly swarmsim_record
                      swarmsim_experiment)
target_compile_options(swarmsim_python PRIVATE -Wall -Wextra)

# The pure-Python files, copied next to the extension at every build.
file(GLOB SWARMSIM_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/swarmsim/*.py)
foreach(src ${SWARMSIM_PY_SOURCES})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/swarmsim/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy ${src} ${CMAKE_CURRENT_BINARY_DIR}/swarmsim/${name}
                     DEPENDS ${src})
  list(APPEND SWARMSIM_PY_COPIES ${CMAKE_CURRENT_BINARY_DIR}/swarmsim/${name})
endforeach()
add_custom_target(swarmsim_python_files ALL DEPENDS ${SWARMSIM_PY_COPIES})
add_dependencies(swarmsim_python swarmsim_python_files)

# Where `cmake --install` puts the package: Debian's layout for /usr/bin/python3 is
# lib/python3/dist-packages under /usr and lib/python3.X/dist-packages under /usr/local (both on
# its sys.path); under another prefix, PYTHONPATH=PREFIX/<this>.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_swarmsim_py_dir lib/python3/dist-packages)
else()
  set(_swarmsim_py_dir lib/python${SWARMSIM_PYTHON_VERSION}/dist-packages)
endif()
set(SWARMSIM_PYTHON_INSTALL_DIR ${_swarmsim_py_dir} CACHE STRING
    "Install folder of the swarmsim Python package, relative to the prefix")
install(TARGETS swarmsim_python LIBRARY DESTINATION ${SWARMSIM_PYTHON_INSTALL_DIR}/swarmsim)
install(FILES ${SWARMSIM_PY_SOURCES} DESTINATION ${SWARMSIM_PYTHON_INSTALL_DIR}/swarmsim)
message(STATUS "swarmsim: Python package installs into PREFIX/${SWARMSIM_PYTHON_INSTALL_DIR}")

if(SWARMSIM_BUILD_TESTS)
  add_test(NAME python_tests
           COMMAND ${SWARMSIM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;SWARMSIM_BINARY=$<TARGET_FILE:swarmsim>;SWARMSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg"
    TIMEOUT 900)
endif()
