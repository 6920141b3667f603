# The Python module pixsrp._core (nanobind), built by `pip install .` through scikit-build-core
# (pyproject.toml), which installs the component `python` into the wheel: the module, with the
# libraries linked in statically, beside the pure-Python package python/pixsrp.
find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT)
find_package(nanobind CONFIG REQUIRED)
find_package(fmt REQUIRED)

nanobind_add_module(pixsrp_core NB_STATIC
  src/module.cpp
  src/bind_model.cpp
  src/bind_tables.cpp
  src/bind_eval.cpp
)
set_target_properties(pixsrp_core PROPERTIES OUTPUT_NAME _core)
target_link_libraries(pixsrp_core PRIVATE pixsrp::pixsrp pixsrp::eval pixsrp_internal fmt::fmt)
install(TARGETS pixsrp_core LIBRARY DESTINATION pixsrp COMPONENT python)
