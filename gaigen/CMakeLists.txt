# The generator: spec -> algebra -> symbolic expansion -> C++.
add_library(gaigen_core STATIC
  src/rational.cpp src/algebra.cpp src/congruence.cpp src/spec_parser.cpp src/symbolic.cpp
  src/expand.cpp src/orthogonal_product.cpp src/emit_generic.cpp src/emit_header.cpp src/summary.cpp)
target_include_directories(gaigen_core PUBLIC src)
add_executable(gaigen src/main.cpp)
target_link_libraries(gaigen PRIVATE gaigen_core)

# gaigen_algebra(NAME SPEC): runs gaigen at build time (again whenever the spec
# or the generator changes) and defines the library NAME with the generated
# header and source from the build tree.
function(gaigen_algebra name spec)
  set(out ${CMAKE_BINARY_DIR}/generated/${name})
  add_custom_command(
    OUTPUT ${out}/${name}.hpp ${out}/${name}.cpp ${out}/${name}_testing.hpp
    COMMAND gaigen ${spec} --out ${out}
    DEPENDS gaigen ${spec}
    COMMENT "gaigen: generating ${name} from ${spec}"
    VERBATIM)
  add_library(${name} STATIC ${out}/${name}.cpp ${out}/${name}.hpp)
  target_include_directories(${name} PUBLIC ${out})
endfunction()
