# Tests: raytracer
