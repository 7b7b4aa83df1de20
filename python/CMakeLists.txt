# python: the `quadsim` module (pybind11 from Debian: pybind11-dev, python3-pybind11), built
# into ${CMAKE_BINARY_DIR}/python/quadsim, importable with PYTHONPATH=build/python, and
# installed into the prefix's dist-packages. Debian's interpreter (/usr/bin/python3) is
# preferred to one first on PATH, since Debian's pybind11 and NumPy are built for it.
set(Python3_FIND_UNVERSIONED_NAMES FIRST)
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "quadsim: no Python 3 development files or pybind11; the Python module is not built")
  return()
endif()
set(QUADSIM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
set(QUADSIM_PYTHON ${Python3_EXECUTABLE} PARENT_SCOPE)

# NO_EXTRAS: no link-time optimisation (it would compile the static libraries again at
# link time, serially) and no stripping.
pybind11_add_module(_quadsim NO_EXTRAS bindings.cpp spec_bindings.cpp controller_bindings.cpp)
target_link_libraries(_quadsim PRIVATE quadsim_scenario)
set_target_properties(_quadsim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/quadsim)

# The package's Python files beside the extension; _paths.py names the asset root (the
# source tree's here, the installed one in the install).
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/python/quadsim)
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/quadsim/*.py)
foreach(file ${package_files})
  configure_file(${file} ${CMAKE_BINARY_DIR}/python/quadsim/ COPYONLY)
endforeach()
file(WRITE ${CMAKE_BINARY_DIR}/python/quadsim/_paths.py "ASSET_ROOT = \"${PROJECT_SOURCE_DIR}/assets\"\n")

set(site lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages/quadsim)
install(TARGETS _quadsim LIBRARY DESTINATION ${site})
install(FILES ${package_files} DESTINATION ${site})
install(CODE "file(WRITE \"\$ENV{DESTDIR}${CMAKE_INSTALL_PREFIX}/${site}/_paths.py\"
  \"ASSET_ROOT = \\\"${CMAKE_INSTALL_PREFIX}/${QUADSIM_INSTALL_ASSETDIR}\\\"\\n\")")
