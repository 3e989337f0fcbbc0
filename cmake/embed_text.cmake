# Writes OUT, a C++ source defining `const char* const NAME` with the text of IN (a raw string
# literal), so the report's JavaScript and CSS live in their own files yet ship inside the binary.
# Usage: cmake -DIN=file.js -DOUT=file.cpp -DNAME=kSymbol -P embed_text.cmake
file(READ "${IN}" text)
string(FIND "${text}" ")occnav_embed\"" bad)
if(NOT bad EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter")
endif()
set(content "// Generated from ${IN} by cmake/embed_text.cmake; do not edit.\nnamespace occnav::report_assets {\nextern const char* const ${NAME};\nconst char* const ${NAME} = R\"occnav_embed(${text})occnav_embed\";\n}\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
  if(old STREQUAL content)
    return()
  endif()
endif()
file(WRITE "${OUT}" "${content}")
