# The Python module under pytest (Debian's python3-pytest), from the build tree; and once more
# after `cmake --install` into a scratch prefix, from there.
add_test(NAME python_module
         COMMAND ${SWIMBENCH_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_module PROPERTIES LABELS integration
  ENVIRONMENT "PYTHONPATH=${SWIMBENCH_PYTHON_MODULE_DIR};SWIMBENCH_EXAMPLES=${SWIMBENCH_EXAMPLES_DIR};SWIMBENCH_TEST_DATA=${SWIMBENCH_TEST_DATA_DIR};SWIMBENCH_BINARY=$<TARGET_FILE:swimbench>;MPLBACKEND=Agg")
add_test(NAME python_module_installed
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_test.sh ${CMAKE_BINARY_DIR}
                 ${SWIMBENCH_PYTHON} ${SWIMBENCH_EXAMPLES_DIR})
set_tests_properties(python_module_installed PROPERTIES LABELS integration)
add_test(NAME python_analysis_example
         COMMAND ${SWIMBENCH_PYTHON} ${PROJECT_SOURCE_DIR}/examples/analysis.py --points 5
                 --out ${CMAKE_CURRENT_BINARY_DIR}/analysis)
set_tests_properties(python_analysis_example PROPERTIES LABELS integration
  ENVIRONMENT "PYTHONPATH=${SWIMBENCH_PYTHON_MODULE_DIR};MPLBACKEND=Agg")
