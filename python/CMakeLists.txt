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

# The Orekit adapter's jar (java/, docs/orekit.md), into the wheel beside the package as
# pixsrp/java/pixsrp-orekit.jar, when a JDK and Maven are here; pixsrp.orekit runs it in
# orekit-jpype's JVM. Without them the package installs without it, and says so.
find_program(PIXSRP_MVN mvn)
find_program(PIXSRP_JAVAC javac)
if(PIXSRP_MVN AND PIXSRP_JAVAC)
  file(GLOB pixsrp_java_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/java/src/main/java/org/pixsrp/orekit/*.java)
  set(pixsrp_jar ${CMAKE_CURRENT_BINARY_DIR}/java/pixsrp-orekit.jar)
  add_custom_command(OUTPUT ${pixsrp_jar}
    COMMAND ${PIXSRP_MVN} -q -B -DskipTests -Dpixsrp.java.build=${CMAKE_CURRENT_BINARY_DIR}/java -f ${PROJECT_SOURCE_DIR}/java/pom.xml package
    DEPENDS ${PROJECT_SOURCE_DIR}/java/pom.xml ${pixsrp_java_sources}
    COMMENT "Building the Orekit adapter's jar with Maven")
  add_custom_target(pixsrp_orekit_jar ALL DEPENDS ${pixsrp_jar})
  install(FILES ${pixsrp_jar} DESTINATION pixsrp/java COMPONENT python)
else()
  message(STATUS "pixsrp: no JDK or no Maven: the Orekit adapter's jar is not built (pixsrp.orekit needs it)")
endif()
