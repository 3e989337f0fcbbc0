# The Python package's tests (python/tests, run with python3-pytest), one CTest test per file.
# Without the module (pybind11 or NumPy missing, or the sanitizer build) each is reported as
# skipped, saying why, rather than failing.
file(GLOB OCCNAV_PY_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/tests/test_*.py)
foreach(t ${OCCNAV_PY_TESTS})
  get_filename_component(n ${t} NAME_WE)
  if(OCCNAV_HAVE_PYTHON)
    add_test(NAME python.${n}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/python/tests)
    set_tests_properties(python.${n} PROPERTIES LABELS python TIMEOUT 600 ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;OCCNAV_BINARY=$<TARGET_FILE:occnav>;OCCNAV_SOURCE_DIR=${CMAKE_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  else()
    add_test(NAME python.${n} COMMAND sh -c "echo 'Python module not built: ${OCCNAV_PYTHON_WHY}'; exit 77")
    set_tests_properties(python.${n} PROPERTIES LABELS python SKIP_RETURN_CODE 77)
  endif()
endforeach()
