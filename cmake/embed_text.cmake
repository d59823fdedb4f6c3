# Embeds text files as std::string_view constants, so shaders load without depending on the
# working directory (STYLE: shaders are real files, embedded at build time).
# Usage: cmake -DOUTPUT=file.hpp -DNAMESPACE=ns -DINPUTS="a.vert;b.frag" -P embed_text.cmake
# Each input becomes `name_ext` (basic.vert -> basic_vert).
set(content "// Generated from ${INPUTS} by cmake/embed_text.cmake. Do not edit.\n#pragma once\n#include <string_view>\nnamespace ${NAMESPACE} {\n")
foreach(input IN LISTS INPUTS)
  get_filename_component(name "${input}" NAME)
  string(REPLACE "." "_" name "${name}")
  string(REPLACE "-" "_" name "${name}")
  file(READ "${input}" text)
  string(APPEND content "inline constexpr std::string_view ${name} = R\"embedded(${text})embedded\";\n")
endforeach()
string(APPEND content "} // namespace ${NAMESPACE}\n")
file(WRITE "${OUTPUT}.tmp" "${content}")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
