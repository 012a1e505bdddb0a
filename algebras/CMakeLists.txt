# The algebra specs of the GA models (those the registry names, raytracer/models/registry.cmake); generated code goes to
# build/generated/NAME/, never to git. For profile-guided builds
# (scripts/pgo.sh), GAIGEN_SPEC_DIR chooses the specs (algebras/thin has no
# functions at all) and GAIGEN_PROFILE_DIR the profiles read back: every
# NAME*.profile there is a profile of algebra NAME.
set(GAIGEN_SPEC_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE PATH "Directory of the model algebras' specs")
set(GAIGEN_PROFILE_DIR "" CACHE PATH "Directory of profiles to read back (empty: none)")
# Extra compile options of the algebras' generated sources (empty: the build
# type's; scripts/sanitize.sh: -O0, where c3ga.cpp takes 4 s against 64 s at -O1).
set(GAIGEN_ALGEBRAS_COMPILE_OPTIONS "" CACHE STRING "Extra compile options of the model algebras' generated sources")
option(GAIGEN_ONLY_USED "Keep only the functions the profiles saw called" OFF)
rt_registry_algebras(model_algebras)
foreach(algebra IN LISTS model_algebras)
  set(profile_options)
  if(GAIGEN_PROFILE_DIR)
    file(GLOB profiles ${GAIGEN_PROFILE_DIR}/${algebra}*.profile)
    if(profiles)
      set(profile_options PROFILE ${profiles})
      if(GAIGEN_ONLY_USED)
        list(APPEND profile_options ONLY_USED)
      endif()
    endif()
  endif()
  gaigen_add_algebra(TARGET ${algebra} SPEC ${GAIGEN_SPEC_DIR}/${algebra}.gaspec ${profile_options})
  target_compile_options(${algebra} PRIVATE ${GAIGEN_ALGEBRAS_COMPILE_OPTIONS})
endforeach()
