# The build enforces the module graph (cmake/ToileModule.cmake): a module
# sees only the headers of the modules it depends on. Each probe compiles a
# one-line source that includes one header, with exactly the include paths a
# module's own sources get (those of a probe target linked to that module):
# the forbidden includes must fail with "no such file", and one allowed
# include per probed module must compile, so that a probe cannot pass for
# another reason.
#
# toile_layering_probe(MODULE HEADER ALLOWED|FORBIDDEN)
function(toile_layering_probe module header expect)
  # A header that is gone would make a forbidden probe pass for nothing.
  if(NOT EXISTS ${PROJECT_SOURCE_DIR}/src/${header})
    message(FATAL_ERROR "layering probe: ${header} is not in src/")
  endif()
  string(MAKE_C_IDENTIFIER "${module}_${header}" id)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/layering/${id}.cpp)
  file(WRITE ${source} "#include \"${header}\"\n")
  set(probe layering_probe_${id})
  add_library(${probe} OBJECT EXCLUDE_FROM_ALL ${source})
  target_link_libraries(${probe} PRIVATE toile_${module})
  if(expect STREQUAL "FORBIDDEN")
    set(name "Layering.${module}_cannot_include_${header}")
  else()
    set(name "Layering.${module}_includes_${header}")
  endif()
  add_test(NAME ${name}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only
                   "-I$<JOIN:$<TARGET_PROPERTY:${probe},INCLUDE_DIRECTORIES>,;-I>" ${source}
           COMMAND_EXPAND_LISTS)
  # A forbidden include passes only by the compiler's own words for a
  # missing header (GCC: "toile/…: No such file or directory", clang:
  # "'toile/…' file not found"), whatever the exit code: any other error
  # fails the probe.
  if(expect STREQUAL "FORBIDDEN")
    set_tests_properties(${name} PROPERTIES LABELS layering PASS_REGULAR_EXPRESSION
                         "${header}'?:? (No such file or directory|file not found)")
  else()
    set_tests_properties(${name} PROPERTIES LABELS layering)
  endif()
endfunction()

toile_layering_probe(warp toile/warp/curve.hpp ALLOWED)
toile_layering_probe(warp toile/mapping/region.hpp FORBIDDEN)
toile_layering_probe(warp toile/image/hsi.hpp FORBIDDEN)
toile_layering_probe(image toile/warp/curve.hpp FORBIDDEN)
toile_layering_probe(pattern toile/geometry/polygon.hpp ALLOWED)
toile_layering_probe(pattern toile/sim/cloth_model.hpp FORBIDDEN)
toile_layering_probe(collide toile/mesh/triangle_mesh.hpp ALLOWED)
toile_layering_probe(collide toile/sim/cloth_model.hpp FORBIDDEN)
toile_layering_probe(mesh toile/collide/octree.hpp FORBIDDEN)
toile_layering_probe(sim toile/collide/collider.hpp ALLOWED)
toile_layering_probe(sim toile/drape/drape.hpp FORBIDDEN)
toile_layering_probe(render toile/mesh/triangle_mesh.hpp FORBIDDEN)
toile_layering_probe(catalog toile/drape/drape.hpp FORBIDDEN)

# The graph drawn in docs/architecture.md is the build's.
add_test(NAME Layering.TheDrawnGraphIsTheBuilds
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_module_graph.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(Layering.TheDrawnGraphIsTheBuilds PROPERTIES LABELS layering)
