# ctest's consumer.find_package: installs the build tree into a fresh prefix, then
# configures, builds and runs the project beside this script against it, as another
# project would use Reef. Fails unless the consumer prints a positive triangle count, or
# when its compile read a CGAL (or tinygltf, yaml-cpp) header.
#
#   cmake -DREEF_BUILD_DIR=build -DREEF_CONSUMER_SOURCE=tests/consumer -DREEF_WORK_DIR=DIR
#         -DREEF_SOURCE_DIR=. "-DREEF_FRONT_DOOR=compiler/include/reef/reef.hpp;..."
#         [-DREEF_CXX=c++] [-DREEF_GENERATOR=...] -P tests/consumer/run_consumer.cmake
foreach(var REEF_BUILD_DIR REEF_CONSUMER_SOURCE REEF_WORK_DIR REEF_SOURCE_DIR REEF_FRONT_DOOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_consumer.cmake needs -D${var}=...")
  endif()
endforeach()

# A fresh directory per run, so that two runs at once (two ctest sessions) never share one.
string(TIMESTAMP stamp "%Y%m%d%H%M%S%f")
string(RANDOM LENGTH 8 tag)
set(work ${REEF_WORK_DIR}/${stamp}-${tag})
set(prefix ${work}/prefix)
set(build ${work}/build)
file(REMOVE_RECURSE ${work})
file(MAKE_DIRECTORY ${work})

function(run what)
  string(TIMESTAMP start "%s")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(TIMESTAMP end "%s")
  math(EXPR seconds "${end} - ${start}")
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "consumer: ${what} failed (${rc}): ${command}\n${out}\n${err}")
  endif()
  message(STATUS "consumer: ${what}: ${seconds} s")
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

run("install" ${CMAKE_COMMAND} --install ${REEF_BUILD_DIR} --prefix ${prefix})
set(front_door)
foreach(f ${REEF_FRONT_DOOR})
  get_filename_component(name ${f} NAME)
  list(APPEND front_door reef/${name})
endforeach()
foreach(f bin/reefc include/reef/reef.hpp)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "consumer: the install lacks ${f}")
  endif()
endforeach()

# reefc's man page and bash completion, written from its --help at build time: the page has
# a section per subcommand with its options, and the completion completes them.
file(READ ${prefix}/share/man/man1/reefc.1 man)
foreach(want ".TH REEFC 1" ".SH \"REEFC COMPILE\"" ".SH \"REEFC VALIDATE\"" ".SH \"REEFC TREE\"" ".SH \"REEFC RENDER\""
             ".SH \"REEFC SCHEMA\"" "--quality" "--warnings-as-errors" "--markdown" "Examples:" "Exit codes: 0 success")
  string(FIND "${man}" "${want}" hit)
  if(hit EQUAL -1)
    message(FATAL_ERROR "consumer: the installed man page lacks ${want}")
  endif()
endforeach()
set(completion ${prefix}/share/bash-completion/completions/reefc)
foreach(words "reefc co|compile" "reefc compile --qual|--quality" "reefc validate --warn|--warnings-as-errors" "reefc tree --che|--check")
  string(REPLACE "|" ";" parts "${words}")
  list(GET parts 0 line)
  list(GET parts 1 want)
  string(REPLACE " " ";" line_words "${line}")
  list(LENGTH line_words count)
  math(EXPR cword "${count} - 1")
  execute_process(COMMAND bash -c "source '${completion}' && COMP_WORDS=(${line}) && COMP_CWORD=${cword} && _reefc && echo \"\${COMPREPLY[*]}\""
    OUTPUT_VARIABLE got OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT got STREQUAL want)
    message(FATAL_ERROR "consumer: bash completion of '${line}' gave '${got}', expected '${want}'")
  endif()
endforeach()
message(STATUS "consumer: man page and bash completion installed and complete")

# The front door only: every other header of the source tree (the kinds, descriptors,
# registry, heap tuning, the pipeline's own) stays out of the install, at any path.
file(GLOB_RECURSE source_headers RELATIVE ${REEF_SOURCE_DIR} ${REEF_SOURCE_DIR}/runtime/*.hpp ${REEF_SOURCE_DIR}/compiler/*.hpp)
list(LENGTH source_headers source_count)
if(source_count LESS 40)
  message(FATAL_ERROR "consumer: only ${source_count} headers found under ${REEF_SOURCE_DIR}")
endif()
foreach(h ${source_headers})
  list(FIND REEF_FRONT_DOOR ${h} public)
  string(REGEX REPLACE "^.*/(reef/.*)$" "\\1" installed_as ${h})
  if(public EQUAL -1 AND EXISTS ${prefix}/include/${installed_as})
    message(FATAL_ERROR "consumer: the install holds the private header ${installed_as} (${h})")
  endif()
endforeach()
file(GLOB_RECURSE installed_all RELATIVE ${prefix}/include ${prefix}/include/*)
foreach(h ${installed_all})
  list(FIND front_door ${h} public)
  if(public EQUAL -1)
    message(FATAL_ERROR "consumer: the install holds ${h}, which is not in the front door (${front_door})")
  endif()
endforeach()
list(LENGTH installed_all installed_count)
if(installed_count GREATER 12)
  message(FATAL_ERROR "consumer: ${installed_count} installed headers, more than the front door's 12")
endif()
# Every installed header compiles on its own, against the install alone: none includes a
# header left out of it.
file(GLOB_RECURSE installed RELATIVE ${prefix}/include ${prefix}/include/reef/*.hpp)
list(SORT installed)
foreach(h ${installed})
  string(MAKE_C_IDENTIFIER ${h} stem)
  file(WRITE ${work}/headers/${stem}.cpp "#include <${h}>\n")
endforeach()
list(LENGTH installed header_count)
message(STATUS "consumer: ${header_count} installed headers")

set(configure ${CMAKE_COMMAND} -S ${REEF_CONSUMER_SOURCE} -B ${build} -DCMAKE_BUILD_TYPE=Release
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DREEF_HEADER_SOURCES_DIR=${work}/headers)
if(REEF_CXX)
  list(APPEND configure -DCMAKE_CXX_COMPILER=${REEF_CXX})
endif()
if(REEF_GENERATOR)
  list(APPEND configure -G ${REEF_GENERATOR})
endif()
run("configure" ${configure})

# The package found must be the one just installed, not another Reef on the machine.
file(STRINGS ${build}/CMakeCache.txt reef_dir REGEX "^Reef_DIR:")
string(REGEX REPLACE "^Reef_DIR:[A-Z]+=" "" reef_dir "${reef_dir}")
file(REAL_PATH "${reef_dir}" reef_dir)
file(REAL_PATH "${prefix}" real_prefix)
string(FIND "${reef_dir}" "${real_prefix}/" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "consumer: found Reef at ${reef_dir}, not in ${prefix}")
endif()

run("build" ${CMAKE_COMMAND} --build ${build})

# Cheap to compile: no header of CGAL, tinygltf or yaml-cpp reaches the consumer.
file(GLOB_RECURSE depfiles ${build}/CMakeFiles/*.d)
foreach(d ${depfiles})
  file(READ ${d} deps)
  foreach(heavy "/CGAL/" "tiny_gltf.h" "yaml-cpp/")
    string(FIND "${deps}" "${heavy}" hit)
    if(NOT hit EQUAL -1)
      message(FATAL_ERROR "consumer: its compile read ${heavy} headers (${d})")
    endif()
  endforeach()
endforeach()

run("run" ${build}/reef_consumer)
string(STRIP "${run_output}" run_output)
message(STATUS "consumer: ${run_output}")
if(NOT run_output MATCHES "^triangles: ([0-9]+)$" OR CMAKE_MATCH_1 EQUAL 0)
  message(FATAL_ERROR "consumer: expected 'triangles: N' with N > 0, got '${run_output}'")
endif()
file(REMOVE_RECURSE ${work})  # kept only when the test fails, to look into
