# The generator: spec -> algebra -> symbolic expansion -> C++.
