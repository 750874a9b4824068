# The layering rule of docs/design.md section 3, checked when CMake configures: a core library
# (every library declared under src/ that is not one of the DDS layers below) must not reach DDS
# through its link closure. A new library under src/ is core by default, so it is checked
# without anyone having to remember to list it.
#
#   orchard_nav_check_layering(SOURCE_DIR <dir> DDS_LAYERS <target>... FORBIDDEN <target>...)
#
# Walks every directory below SOURCE_DIR, takes each library target there that is not in
# DDS_LAYERS, follows LINK_LIBRARIES and INTERFACE_LINK_LIBRARIES (through $<LINK_ONLY:…>) over
# every target they name, and stops the configure with FATAL_ERROR naming the library and the
# path by which it reaches one of FORBIDDEN.

# Libraries a target links directly (both link properties, generator wrappers removed).
function(_orchard_nav_direct_links target out_var)
  set(result "")
  foreach(property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(links ${target} ${property})
    if(NOT links)
      continue()
    endif()
    foreach(link IN LISTS links)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" link "${link}")
      if(link MATCHES "^\\$<" OR link MATCHES "^-")
        continue()  # other generator expressions and linker flags name no target
      endif()
      list(APPEND result ${link})
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES result)
  set(${out_var} ${result} PARENT_SCOPE)
endfunction()

# Breadth-first search from `root` for a member of `forbidden`; sets out_var to the path
# "root -> a -> b -> forbidden" or to "" when none is reachable.
function(_orchard_nav_find_forbidden root forbidden out_var)
  set(queue ${root})
  set(seen ${root})
  set(path_${root} ${root})
  while(queue)
    list(POP_FRONT queue current)
    _orchard_nav_direct_links(${current} links)
    foreach(link IN LISTS links)
      if(link IN_LIST seen)
        continue()
      endif()
      list(APPEND seen ${link})
      set(path_${link} "${path_${current}} -> ${link}")
      if(link IN_LIST forbidden)
        set(${out_var} "${path_${link}}" PARENT_SCOPE)
        return()
      endif()
      if(TARGET ${link})
        get_target_property(aliased ${link} ALIASED_TARGET)
        if(aliased)
          set(path_${aliased} "${path_${link}}")
          list(APPEND queue ${aliased})
          if(aliased IN_LIST forbidden)
            set(${out_var} "${path_${link}} (${aliased})" PARENT_SCOPE)
            return()
          endif()
        else()
          list(APPEND queue ${link})
        endif()
      endif()
    endforeach()
  endwhile()
  set(${out_var} "" PARENT_SCOPE)
endfunction()

function(_orchard_nav_library_targets dir out_var)
  set(result "")
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(type MATCHES "^(STATIC|SHARED|MODULE|OBJECT|INTERFACE)_LIBRARY$")
      list(APPEND result ${target})
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdir IN LISTS subdirs)
    _orchard_nav_library_targets(${subdir} sub_result)
    list(APPEND result ${sub_result})
  endforeach()
  set(${out_var} ${result} PARENT_SCOPE)
endfunction()

function(orchard_nav_check_layering)
  cmake_parse_arguments(arg "" "SOURCE_DIR" "DDS_LAYERS;FORBIDDEN" ${ARGN})
  set(libraries "")
  get_property(subdirs DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} PROPERTY SUBDIRECTORIES)
  foreach(subdir IN LISTS subdirs)
    cmake_path(IS_PREFIX arg_SOURCE_DIR "${subdir}" NORMALIZE below)
    if(below)
      _orchard_nav_library_targets(${subdir} found)
      list(APPEND libraries ${found})
    endif()
  endforeach()
  set(checked 0)
  foreach(library IN LISTS libraries)
    if(library IN_LIST arg_DDS_LAYERS)
      continue()
    endif()
    math(EXPR checked "${checked} + 1")
    _orchard_nav_find_forbidden(${library} "${arg_FORBIDDEN}" path)
    if(path)
      message(FATAL_ERROR
        "Layering (docs/design.md section 3): a core library reaches DDS.\n"
        "  ${library} reaches DDS through ${path}\n"
        "Core libraries compile and test without DDS; move the DDS part into a component or "
        "the ros layer, or, if ${library} is itself a DDS layer, list it in DDS_LAYERS "
        "(top-level CMakeLists.txt and docs/development.md).")
    endif()
  endforeach()
  message(STATUS "Layering: ${checked} core libraries checked, none reaches DDS")
endfunction()
