# The Python module (docs/python.md): pybind11 from Debian (pybind11-dev),
# built against Debian's python3 (NumPy and pandas are Debian's too), into
# ${CMAKE_BINARY_DIR}/python/jumpsweep/ with the package's Python files, so
# that `PYTHONPATH=build/python python3 -c "import jumpsweep"` works.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, whatever python3 is first on PATH
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)

set(JS_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/jumpsweep)
pybind11_add_module(_jumpsweep python/bindings/module.cpp python/bindings/convert.cpp
                    python/bindings/simulate_bindings.cpp python/bindings/run_bindings.cpp
                    python/bindings/store_bindings.cpp)
target_link_libraries(_jumpsweep PRIVATE js_run js_cli)
set_target_properties(_jumpsweep PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${JS_PYTHON_DIR})
configure_file(python/jumpsweep/__init__.py ${JS_PYTHON_DIR}/__init__.py COPYONLY)
