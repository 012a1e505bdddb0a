add_subdirectory(gaigen)
add_subdirectory(assets)
add_subdirectory(raytracer)
add_subdirectory(models)
