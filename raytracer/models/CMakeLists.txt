# Every configuration of every model in the registry (registry.cmake beside
# this file, rt_model_configurations), through rt_add_model (../CMakeLists.txt).
get_property(rt_models GLOBAL PROPERTY RT_MODELS)
foreach(model IN LISTS rt_models)
  rt_model_get(header ${model} HEADER)
  rt_model_get(type ${model} TYPE)
  rt_model_get(algebra ${model} ALGEBRA)
  rt_model_configurations(configurations ${model})
  foreach(c IN LISTS configurations)
    string(REPLACE "|" ";" c "${c}")
    list(GET c 0 impl)
    list(GET c 1 precision)
    if(algebra)
      rt_add_model(MODEL ${model} IMPL ${impl} PRECISION ${precision}
                   TYPE "${type}<${precision}, ${algebra}::impl<${precision}>::${impl}>"
                   HEADER ${header} LIBRARIES ${algebra})
    else()
      rt_add_model(MODEL ${model} PRECISION ${precision} TYPE "${type}<${precision}>" HEADER ${header})
    endif()
  endforeach()
endforeach()
