# The algebra specs, generated at build time into the build tree.
