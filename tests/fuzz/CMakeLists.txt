# libFuzzer harnesses for the readers of outside input: the spec parser, the
# profile reader, the scene parser, the OBJ loader, the Assimp path of the
# other mesh formats and the PNG reader. Built only with clang and
# FIVE_MODELS_FUZZ=ON (scripts/fuzz.sh configures such a tree).
foreach(reader spec profile scene obj assimp png)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_spec PRIVATE gaigen_core)
target_link_libraries(fuzz_profile PRIVATE gaigen_core)
target_compile_definitions(fuzz_profile PRIVATE FUZZ_E3GA_SPEC="${PROJECT_SOURCE_DIR}/algebras/e3ga.gaspec")
foreach(reader scene obj assimp png)
  target_link_libraries(fuzz_${reader} PRIVATE rt_core rt_assets)
endforeach()
