# cmake -DOUT=FILE -DINPUTS="a.hpp;b.hpp" -P GaigenEmbedRuntime.cmake
#
# Writes OUT, a C++ header with one string per runtime header of
# gaigen/runtime/: the text between its lines "// gaigen-embed-begin" and
# "// gaigen-embed-end", verbatim, named after the file (ratio.hpp -> ratio).
# The generator writes those strings into the generated code, so that the
# generated files stay self-contained.
set(text "// Generated from gaigen/runtime/ by cmake/GaigenEmbedRuntime.cmake. Do not edit.\n#pragma once\n\nnamespace gaigen::runtime_text {\n\n")
foreach(input IN LISTS INPUTS)
  file(READ "${input}" content)
  set(begin_marker "// gaigen-embed-begin\n")
  string(FIND "${content}" "${begin_marker}" begin)
  string(FIND "${content}" "// gaigen-embed-end\n" end)
  if(begin EQUAL -1 OR end EQUAL -1 OR end LESS begin)
    message(FATAL_ERROR "${input}: no '// gaigen-embed-begin' line before a '// gaigen-embed-end' line")
  endif()
  string(LENGTH "${begin_marker}" marker_length)
  math(EXPR begin "${begin} + ${marker_length}")
  math(EXPR length "${end} - ${begin}")
  string(SUBSTRING "${content}" ${begin} ${length} body)
  if(body MATCHES "\\)gaigen_rt\"")
    message(FATAL_ERROR "${input}: the text holds the raw string's delimiter ')gaigen_rt\"'")
  endif()
  get_filename_component(name "${input}" NAME_WE)
  string(APPEND text "inline constexpr const char* ${name} = R\"gaigen_rt(${body})gaigen_rt\";\n\n")
endforeach()
string(APPEND text "}  // namespace gaigen::runtime_text\n")
file(CONFIGURE OUTPUT "${OUT}" CONTENT "${text}" @ONLY)
