# Writes a C++ source holding every .msg/.srv file under ROOT as a raw string literal, so the
# type registry (type hashes, ros2msg schemas) is built from the same text as the IDL.
# Usage: cmake -DROOT=<idl dir> -DOUT=<file.cpp> -P embed_definitions.cmake
file(GLOB_RECURSE definitions RELATIVE ${ROOT} ${ROOT}/*.msg ${ROOT}/*.srv)
list(SORT definitions)
set(body "")
foreach(relative IN LISTS definitions)
  file(READ ${ROOT}/${relative} text)
  string(REGEX REPLACE "\\.(msg|srv)$" "" type_name ${relative})
  string(APPEND body "    {\"${type_name}\", R\"orchard_nav_def(${text})orchard_nav_def\"},\n")
endforeach()
file(WRITE ${OUT}.tmp
"// Generated at build time by cmake/embed_definitions.cmake from idl/; do not edit.
#include \"orchard_nav/msgs/embedded_definitions.hpp\"

namespace orchard_nav::msgs {

const std::vector<EmbeddedDefinition>& embeddedDefinitions() {
  static const std::vector<EmbeddedDefinition> kDefinitions = {
${body}  };
  return kDefinitions;
}

}  // namespace orchard_nav::msgs
")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
