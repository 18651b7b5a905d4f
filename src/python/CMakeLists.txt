# The Python package popsim: the compiled module popsim._popsim (this folder) and the Python
# files of python/popsim/. The build folder gets an importable package, build/python/popsim/
# (the module and links to the .py files) with build/python/popsim_plot linked beside it, so
# that PYTHONPATH=build/python /usr/bin/python3 -c "import popsim" works after a build;
# `cmake --install` puts both packages into POPSIM_PYTHON_INSTALL_DIR under the prefix.
if(POPSIM_PYTHON STREQUAL "OFF" OR (POPSIM_PYTHON STREQUAL "AUTO" AND
                                    (POPSIM_SANITIZE OR POPSIM_FUZZ)))
  return()  # a sanitized module would load only into a sanitized interpreter
endif()
# The system Python, which has Debian's numpy and pytest (another python3 may come first on
# PATH).
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
if(POPSIM_PYTHON STREQUAL "AUTO")
  find_package(pybind11 2.6 CONFIG QUIET)
  if(NOT pybind11_FOUND)
    message(STATUS "popsim: pybind11 not found, the Python module is not built (tools/setup "
                   "installs it; -DPOPSIM_PYTHON=ON requires it)")
    return()
  endif()
else()
  find_package(pybind11 2.6 CONFIG REQUIRED)
endif()

set(package ${PROJECT_BINARY_DIR}/python/popsim)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: without pybind11's link-time optimization, whose serial link takes a minute on 2
# cores (and warns, which -Werror builds would refuse) for no measurable gain: the engines are
# in the static libraries, compiled without it.
pybind11_add_module(popsim_python MODULE NO_EXTRAS ${sources})
set_target_properties(popsim_python PROPERTIES OUTPUT_NAME _popsim LIBRARY_OUTPUT_DIRECTORY
                                               ${package})
target_link_libraries(popsim_python PRIVATE popsim::popsim fmt::fmt popsim_warnings)

# Links, not copies: an edited .py file is imported at once (a new one after re-running cmake).
set(python_sources ${PROJECT_SOURCE_DIR}/python)
file(GLOB package_files CONFIGURE_DEPENDS RELATIVE ${python_sources}/popsim
     ${python_sources}/popsim/*.py ${python_sources}/popsim/*.pyi ${python_sources}/popsim/py.typed)
file(MAKE_DIRECTORY ${package})
set(links ${PROJECT_BINARY_DIR}/python/popsim_plot)
set(targets ${python_sources}/popsim_plot)
foreach(file ${package_files})
  list(APPEND links ${package}/${file})
  list(APPEND targets ${python_sources}/popsim/${file})
endforeach()
foreach(link target IN ZIP_LISTS links targets)
  if(NOT IS_SYMLINK ${link})
    file(CREATE_LINK ${target} ${link} SYMBOLIC)
  endif()
endforeach()

set(POPSIM_PYTHON_INSTALL_DIR
    "lib/python${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}/site-packages"
    CACHE STRING "Where `cmake --install` puts the packages popsim and popsim_plot (under the prefix)")
install(TARGETS popsim_python LIBRARY DESTINATION ${POPSIM_PYTHON_INSTALL_DIR}/popsim)
install(DIRECTORY ${python_sources}/popsim ${python_sources}/popsim_plot
        DESTINATION ${POPSIM_PYTHON_INSTALL_DIR} PATTERN __pycache__ EXCLUDE)
