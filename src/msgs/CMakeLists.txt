# Interface definitions: idl/*.msg|srv → (embedded text, type registry) → IDL → fastddsgen.
find_package(OpenSSL REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(idl_root ${PROJECT_SOURCE_DIR}/idl)
file(GLOB_RECURSE definition_files CONFIGURE_DEPENDS ${idl_root}/*.msg ${idl_root}/*.srv)

# 1. The definitions embedded in a DDS-free library: parser, type hashes, ros2msg text.
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_definitions.cpp)
add_custom_command(
  OUTPUT ${embedded_cpp}
  COMMAND ${CMAKE_COMMAND} -DROOT=${idl_root} -DOUT=${embedded_cpp}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_definitions.cmake
  DEPENDS ${definition_files} ${PROJECT_SOURCE_DIR}/cmake/embed_definitions.cmake
  COMMENT "Embedding interface definitions from idl/")
add_library(orchard_nav_msgdefs STATIC
  msg_spec.cpp type_registry.cpp builtin_types.cpp ${embedded_cpp})
target_include_directories(orchard_nav_msgdefs PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(orchard_nav_msgdefs PRIVATE orchard_nav_warnings OpenSSL::Crypto)

add_executable(orchard_nav_msggen msggen_main.cpp)
target_link_libraries(orchard_nav_msggen PRIVATE orchard_nav_msgdefs orchard_nav_warnings)

# 2. IDL in rosidl's layout, then fastddsgen -typeros2 per package folder (one JVM start each).
set(idl_out ${CMAKE_CURRENT_BINARY_DIR}/idl)
set(gen_out ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(tmp_out ${CMAKE_CURRENT_BINARY_DIR}/fastddsgen_tmp)
set(all_idl "")
set(package_dirs "")
foreach(file IN LISTS definition_files)
  file(RELATIVE_PATH relative ${idl_root} ${file})
  if(relative MATCHES "^service_msgs/")
    continue()  # hashed only, no DDS code
  endif()
  string(REGEX REPLACE "\\.(msg|srv)$" "" stem ${relative})
  get_filename_component(dir ${stem} DIRECTORY)
  get_filename_component(name ${stem} NAME)
  if(relative MATCHES "\\.srv$")
    set(names ${name}_Request ${name}_Response)
  else()
    set(names ${name})
  endif()
  foreach(n IN LISTS names)
    list(APPEND idl_${dir} ${idl_out}/${dir}/${n}.idl)
    list(APPEND gen_${dir} ${gen_out}/${dir}/${n}.cxx ${gen_out}/${dir}/${n}PubSubTypes.cxx)
    list(APPEND all_idl ${idl_out}/${dir}/${n}.idl)
  endforeach()
  list(APPEND package_dirs ${dir})
endforeach()
list(REMOVE_DUPLICATES package_dirs)

# One rule, in its own target, writes every IDL file and a stamp: the fastddsgen rules depend
# on the stamp, so parallel builds never run the generator twice or read a half-written file.
set(idl_stamp ${idl_out}/.stamp)
add_custom_command(
  OUTPUT ${idl_stamp}
  BYPRODUCTS ${all_idl}
  COMMAND orchard_nav_msggen ${idl_out}
  COMMAND ${CMAKE_COMMAND} -E touch ${idl_stamp}
  DEPENDS orchard_nav_msggen ${definition_files}
  COMMENT "Generating IDL from idl/*.msg")
add_custom_target(orchard_nav_idl DEPENDS ${idl_stamp})

set(generated_sources "")
foreach(dir IN LISTS package_dirs)
  add_custom_command(
    OUTPUT ${gen_${dir}}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_out}/${dir} ${tmp_out}/${dir}
    # A temporary folder of its own: fastddsgen's default is shared by every run on the machine,
    # and concurrent runs (parallel builds, other build trees) read each other's files.
    COMMAND ${FASTDDSGEN} -typeros2 -replace -cs -t ${tmp_out}/${dir} -I ${idl_out}
            -d ${gen_out}/${dir} ${idl_${dir}}
    DEPENDS ${idl_stamp}
    WORKING_DIRECTORY ${idl_out}
    COMMENT "fastddsgen ${dir}")
  list(APPEND generated_sources ${gen_${dir}})
endforeach()

# 3. All generated message code, compiled once, in one library.
add_library(orchard_nav_msgs STATIC ${generated_sources})
add_dependencies(orchard_nav_msgs orchard_nav_idl)
target_include_directories(orchard_nav_msgs PUBLIC ${gen_out})
target_link_libraries(orchard_nav_msgs PUBLIC fastcdr fastrtps)
# Generated code is not ours to fix; keep its warnings out of the build log.
target_compile_options(orchard_nav_msgs PRIVATE -w)
# Sanitizer builds (scripts/sanitizers.sh) compile the generated code without instrumentation,
# like the Debian Fast DDS it calls (the script says why), e.g. "-fno-sanitize=all;-O1;-g0".
set(ORCHARD_NAV_GENERATED_CODE_OPTIONS "" CACHE STRING
    "Extra compile options of the generated message code (orchard_nav_msgs)")
target_compile_options(orchard_nav_msgs PRIVATE ${ORCHARD_NAV_GENERATED_CODE_OPTIONS})
