# The Python package, assembled in <build>/python/occnav: the extension _occnav (the C++ core),
# the pure-Python layer (python/occnav/*.py) and typed stubs generated from the registry's
# parameter declarations (tools/gen_stubs.py). Use it with PYTHONPATH=<build>/python.
set(OCCNAV_PY_DIR ${CMAKE_BINARY_DIR}/python/occnav)
set(OCCNAV_PY_DIR ${OCCNAV_PY_DIR} PARENT_SCOPE)

file(GLOB OCCNAV_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation or stripping (faster builds; same code as the CLI's libraries).
pybind11_add_module(occnav_python MODULE NO_EXTRAS ${OCCNAV_PY_SOURCES})
set_target_properties(occnav_python PROPERTIES OUTPUT_NAME _occnav LIBRARY_OUTPUT_DIRECTORY ${OCCNAV_PY_DIR})
target_link_libraries(occnav_python PRIVATE occnav_core occnav_warnings)

file(GLOB OCCNAV_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/occnav/*.py ${CMAKE_CURRENT_SOURCE_DIR}/occnav/py.typed)
set(copied)
foreach(f ${OCCNAV_PY_FILES})
  get_filename_component(n ${f} NAME)
  add_custom_command(OUTPUT ${OCCNAV_PY_DIR}/${n} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${OCCNAV_PY_DIR}/${n}
                     DEPENDS ${f} VERBATIM)
  list(APPEND copied ${OCCNAV_PY_DIR}/${n})
endforeach()
add_custom_command(
  OUTPUT ${OCCNAV_PY_DIR}/__init__.pyi
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
          ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/gen_stubs.py ${OCCNAV_PY_DIR}/__init__.pyi
  DEPENDS occnav_python ${copied} ${CMAKE_CURRENT_SOURCE_DIR}/tools/gen_stubs.py
  COMMENT "Generating the occnav Python stubs" VERBATIM)
add_custom_target(occnav_python_package ALL DEPENDS ${copied} ${OCCNAV_PY_DIR}/__init__.pyi)
