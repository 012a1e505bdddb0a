# The algebra specs of the paper's three GA models; generated code goes to
# build/generated/NAME/, never to git.
foreach(algebra e3ga h3ga c3ga)
  gaigen_algebra(${algebra} ${CMAKE_CURRENT_SOURCE_DIR}/${algebra}.gaspec)
endforeach()
