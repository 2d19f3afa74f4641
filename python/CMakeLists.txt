# The Python API (docs/python.md): the extension module telenano._telenano
# built from python/src/*.cpp against the library's modules, and the package
# python/telenano/ beside it in <build>/python/telenano/, importable with
# PYTHONPATH=<build>/python. `cmake --install` puts the package into
# Debian's Python path (TELENANO_PYTHON_INSTALL_DIR).
#
# Debian's own interpreter unless told otherwise: its numpy, pytest and
# matplotlib are the ones install-deps.sh installs.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)

file(GLOB _py_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO (the library's archives are not LTO objects; a full
# link-time optimisation of them would take minutes).
pybind11_add_module(_telenano MODULE NO_EXTRAS ${_py_src})
target_link_libraries(_telenano PRIVATE telenano_options nlohmann_json::nlohmann_json telenano::core
                      telenano::physics telenano::surface telenano::slave telenano::runtime telenano::experiment
                      telenano::objects telenano::imaging telenano::viewer fmt::fmt)
target_compile_definitions(_telenano PRIVATE TELENANO_VERSION="${PROJECT_VERSION}")
# pybind11's own headers warn under our flags (-Wshadow, -Wold-style-cast): they are system headers here.
target_include_directories(_telenano SYSTEM PRIVATE ${pybind11_INCLUDE_DIRS})
# One translation unit each: every file includes pybind11 already.
set_target_properties(_telenano PROPERTIES UNITY_BUILD OFF LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/telenano)

# The package's Python files, copied beside the module on every build.
file(GLOB _py_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/telenano/*.py ${CMAKE_CURRENT_SOURCE_DIR}/telenano/*.pyi
     ${CMAKE_CURRENT_SOURCE_DIR}/telenano/py.typed)
set(_py_out)
foreach(_f ${_py_files})
  get_filename_component(_n ${_f} NAME)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/python/telenano/${_n}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_f} ${CMAKE_BINARY_DIR}/python/telenano/${_n}
                     DEPENDS ${_f} VERBATIM)
  list(APPEND _py_out ${CMAKE_BINARY_DIR}/python/telenano/${_n})
endforeach()
add_custom_target(telenano_python_files ALL DEPENDS ${_py_out})
# `cmake --build build --target telenano_python`: the module and its package.
add_custom_target(telenano_python ALL DEPENDS _telenano telenano_python_files)

# Debian's path for the install prefix: /usr -> lib/python3/dist-packages,
# elsewhere (/usr/local) lib/python3.X/dist-packages; both are on Debian's sys.path.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_py_dir lib/python3/dist-packages)
else()
  set(_py_dir lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
set(TELENANO_PYTHON_INSTALL_DIR ${_py_dir} CACHE STRING "Where `cmake --install` puts the telenano package")
install(TARGETS _telenano LIBRARY DESTINATION ${TELENANO_PYTHON_INSTALL_DIR}/telenano COMPONENT python)
install(FILES ${_py_files} DESTINATION ${TELENANO_PYTHON_INSTALL_DIR}/telenano COMPONENT python)

if(TELENANO_BUILD_TESTS)
  # The API's tests and the examples (python/tests): pytest on the built
  # package. Debian's interpreter with the build's package first on its path.
  add_test(NAME python_api
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_api PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;TELENANO_SAMPLES=${TELENANO_SAMPLES_DIR};TELENANO_SOURCE_DIR=${PROJECT_SOURCE_DIR};TELENANO_CLI=$<TARGET_FILE:telenano>;MPLBACKEND=Agg"
    TIMEOUT 900)
endif()
