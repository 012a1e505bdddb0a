# libFuzzer harnesses for the readers of outside input: the spec parser,
# the scene parser, the OBJ loader, the Assimp path of the other mesh
# formats and the PNG reader. Built only with clang
# and FIVE_MODELS_FUZZ=ON (scripts/fuzz.sh configures such a tree).
foreach(reader spec scene obj assimp png)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_spec PRIVATE gaigen_core)
foreach(reader scene obj assimp png)
  target_link_libraries(fuzz_${reader} PRIVATE rt_core rt_assets)
endforeach()
