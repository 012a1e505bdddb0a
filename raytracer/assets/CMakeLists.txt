# Meshes, PNG images and procedural textures (model-neutral).
