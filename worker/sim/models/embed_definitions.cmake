# cmake -DOUT=... -DFILES="a.yaml;b.yaml" -P embed_definitions.cmake
# Writes OUT, a C++ source holding each file's text (builtin_definitions.h), rewriting it only
# when the text changed.
include(${CMAKE_CURRENT_LIST_DIR}/../../../cmake/write_if_changed.cmake)
set(entries "")
foreach(file ${FILES})
  get_filename_component(name ${file} NAME)
  file(READ ${file} content)
  string(FIND "${content}" ")sprung_model\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${file} contains the raw-string delimiter )sprung_model\"")
  endif()
  string(APPEND entries "      {\"${name}\", R\"sprung_model(${content})sprung_model\"},\n")
endforeach()
set(text "// Generated from models/*.yaml by worker/sim/models/embed_definitions.cmake.
#include \"worker/sim/models/builtin_definitions.h\"

namespace sprung::sim {

const std::vector<DefinitionFile>& BuiltinDefinitionFiles() {
  static const auto* const files = new std::vector<DefinitionFile>{
${entries}  };
  return *files;
}

}  // namespace sprung::sim
")
write_if_changed(${OUT} "${text}")
