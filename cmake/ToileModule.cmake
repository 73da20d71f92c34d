# toile_module(NAME [SOURCES file...] [DEPENDS target...] [PRIVATE_DEPENDS target...]
#              [HEADERS header...])
#
# The library toile_NAME of the module folder src/toile/NAME (sources are
# relative to src/toile). Its headers are reachable only through the module's
# own include root, ${TOILE_INCLUDE_ROOT}/NAME, which holds one link,
# toile/NAME → src/toile/NAME; a library exports its root, and its DEPENDS
# pass theirs on. So `#include "toile/mapping/…"` compiles only in a module
# that depends on mapping: the dependency graph of docs/architecture.md is
# enforced by the build (tests/layering checks that it is).
#
# HEADERS instead of a folder: the root links those headers of src/toile
# one by one (the base module's error.hpp, file_io.hpp, …).
set(TOILE_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/include)

# toile_include_root(VAR NAME LINK FOLDER): makes the include root
# ${TOILE_INCLUDE_ROOT}/NAME with LINK (a path inside it) pointing at FOLDER,
# and sets VAR to the root.
function(toile_include_root var name link folder)
  set(root ${TOILE_INCLUDE_ROOT}/${name})
  get_filename_component(parent ${root}/${link} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(CREATE_LINK ${folder} ${root}/${link} SYMBOLIC)
  set(${var} ${root} PARENT_SCOPE)
endfunction()

function(toile_module name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS;HEADERS")
  if(arg_HEADERS)
    foreach(header IN LISTS arg_HEADERS)
      toile_include_root(root ${name} toile/${header} ${PROJECT_SOURCE_DIR}/src/toile/${header})
    endforeach()
  else()
    toile_include_root(root ${name} toile/${name} ${PROJECT_SOURCE_DIR}/src/toile/${name})
  endif()

  set(target toile_${name})
  if(arg_SOURCES)
    add_library(${target} STATIC ${arg_SOURCES})
    target_include_directories(${target} PUBLIC ${root})
    target_link_libraries(${target} PUBLIC ${arg_DEPENDS} PRIVATE ${arg_PRIVATE_DEPENDS} toile_warnings)
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${root})
    target_link_libraries(${target} INTERFACE ${arg_DEPENDS})
  endif()
endfunction()
