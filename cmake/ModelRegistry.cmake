# The registry of models (raytracer/models/registry.cmake): rt_model() records
# one model; everything that lists models (the build of the configurations,
# raytrace, rtview, bench/, the tests, the scripts through
# `raytrace --list-configs`) derives from what it recorded.

set(RT_MODELS_DIR ${CMAKE_CURRENT_LIST_DIR}/../raytracer/models)
get_filename_component(RT_MODELS_DIR ${RT_MODELS_DIR} ABSOLUTE)
get_filename_component(RT_PROJECT_DIR ${CMAKE_CURRENT_LIST_DIR}/.. ABSOLUTE)

# rt_model(NAME <name> HEADER models/<stem>.hpp TYPE <class template>
#          [ALGEBRA <algebra>] PRECISIONS <double|float>... [PAPER <row>] [BASELINE])
# A model with an ALGEBRA is built on algebras/<algebra>.gaspec (and has the
# thin spec algebras/thin/<algebra>.gaspec for scripts/pgo.sh --from-thin), in
# both generated implementations: TYPE<P, ALGEBRA::impl<P>::specialized> and
# ::generic. A model without one is TYPE<P>. PAPER is its row in the paper's
# Figure 4, if it has one. BASELINE marks the model every ratio and image
# difference is taken against (3D LA); every other model has its own test
# folder, tests/models/<stem>/. Any mismatch is a configure error.
function(rt_model)
  cmake_parse_arguments(A "BASELINE" "NAME;HEADER;TYPE;ALGEBRA;PAPER" "PRECISIONS" ${ARGN})
  set(where "raytracer/models/registry.cmake: rt_model(${A_NAME})")
  if(A_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "${where}: unexpected arguments: ${A_UNPARSED_ARGUMENTS}")
  endif()
  foreach(req NAME HEADER TYPE PRECISIONS)
    if(NOT A_${req})
      message(FATAL_ERROR "${where}: ${req} is required")
    endif()
  endforeach()
  if(NOT A_NAME MATCHES "^[0-9a-z]+$")
    message(FATAL_ERROR "${where}: NAME must be lower-case letters and digits")
  endif()
  get_property(known GLOBAL PROPERTY RT_MODELS)
  if(A_NAME IN_LIST known)
    message(FATAL_ERROR "${where}: model ${A_NAME} is listed twice")
  endif()
  if(NOT A_HEADER MATCHES "^models/[a-z0-9_]+\\.hpp$" OR NOT EXISTS ${RT_MODELS_DIR}/../${A_HEADER})
    message(FATAL_ERROR "${where}: HEADER ${A_HEADER} is not a file raytracer/models/NAME.hpp")
  endif()
  foreach(p IN LISTS A_PRECISIONS)
    if(NOT p MATCHES "^(double|float)$")
      message(FATAL_ERROR "${where}: PRECISIONS: '${p}' is not double or float")
    endif()
  endforeach()
  if(A_ALGEBRA)
    foreach(spec algebras/${A_ALGEBRA}.gaspec algebras/thin/${A_ALGEBRA}.gaspec)
      if(NOT EXISTS ${RT_PROJECT_DIR}/${spec})
        message(FATAL_ERROR "${where}: ALGEBRA ${A_ALGEBRA} has no spec ${spec}")
      endif()
    endforeach()
  endif()
  get_filename_component(stem ${A_HEADER} NAME_WE)
  if(NOT A_BASELINE AND NOT EXISTS ${RT_PROJECT_DIR}/tests/models/${stem}/CMakeLists.txt)
    message(FATAL_ERROR "${where}: no test folder tests/models/${stem}/ (CMakeLists.txt)")
  endif()
  set_property(GLOBAL APPEND PROPERTY RT_MODELS ${A_NAME})
  foreach(field HEADER TYPE ALGEBRA PAPER BASELINE PRECISIONS)
    set_property(GLOBAL PROPERTY RT_MODEL_${A_NAME}_${field} "${A_${field}}")
  endforeach()
  set_property(GLOBAL PROPERTY RT_MODEL_${A_NAME}_STEM ${stem})
endfunction()

# rt_model_get(VAR MODEL FIELD): FIELD (HEADER, TYPE, ALGEBRA, PAPER, BASELINE,
# PRECISIONS, STEM) of a registered model.
function(rt_model_get var model field)
  get_property(value GLOBAL PROPERTY RT_MODEL_${model}_${field})
  set(${var} "${value}" PARENT_SCOPE)
endfunction()

# rt_registry_check(): after the registry, every header in raytracer/models/
# is a listed model's, and exactly one model is the baseline.
function(rt_registry_check)
  get_property(models GLOBAL PROPERTY RT_MODELS)
  set(headers "")
  set(baselines "")
  foreach(m IN LISTS models)
    rt_model_get(h ${m} HEADER)
    list(APPEND headers ${h})
    rt_model_get(b ${m} BASELINE)
    if(b)
      list(APPEND baselines ${m})
    endif()
  endforeach()
  file(GLOB present RELATIVE ${RT_MODELS_DIR}/.. ${RT_MODELS_DIR}/*.hpp)
  foreach(h IN LISTS present)
    if(NOT h IN_LIST headers)
      message(FATAL_ERROR "raytracer/${h}: a model header that raytracer/models/registry.cmake does not list")
    endif()
  endforeach()
  list(LENGTH baselines n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "raytracer/models/registry.cmake: exactly one model must be BASELINE (found: ${baselines})")
  endif()
endfunction()

# rt_registry_algebras(VAR): the algebras the registered models are built on.
function(rt_registry_algebras var)
  get_property(models GLOBAL PROPERTY RT_MODELS)
  set(out "")
  foreach(m IN LISTS models)
    rt_model_get(a ${m} ALGEBRA)
    if(a)
      list(APPEND out ${a})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES out)
  set(${var} "${out}" PARENT_SCOPE)
endfunction()

# rt_model_configurations(VAR MODEL): the model's configurations as
# "impl|precision" (impl "none" for a model without an algebra), in build order:
# each precision, and in it each implementation.
function(rt_model_configurations var model)
  rt_model_get(algebra ${model} ALGEBRA)
  rt_model_get(precisions ${model} PRECISIONS)
  set(out "")
  foreach(precision IN LISTS precisions)
    if(algebra)
      foreach(impl specialized generic)
        list(APPEND out "${impl}|${precision}")
      endforeach()
    else()
      list(APPEND out "none|${precision}")
    endif()
  endforeach()
  set(${var} ${out} PARENT_SCOPE)
endfunction()

# rt_config_name(VAR MODEL IMPL PRECISION): "MODEL-specialized-double",
# "3dla-double" (IMPL none or empty); as rt::Config::name() (app/config.cpp).
function(rt_config_name var model impl precision)
  if(impl AND NOT impl STREQUAL "none")
    set(${var} ${model}-${impl}-${precision} PARENT_SCOPE)
  else()
    set(${var} ${model}-${precision} PARENT_SCOPE)
  endif()
endfunction()
