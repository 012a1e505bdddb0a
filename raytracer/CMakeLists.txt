# The ray tracer: assets (meshes, PNG, textures), the shared core, the models, the apps.
add_subdirectory(assets)
