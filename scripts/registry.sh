# Sourced by the scripts: the registry of models (raytracer/models/registry.cmake),
# read through cmake/list_registry.cmake, so that no script lists models.
registry_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# One model a line: NAME ALGEBRA BASELINE STEM CLASS (ALGEBRA "-" for none; BASELINE 0 or 1).
registry_models() { cmake -P "$registry_root/cmake/list_registry.cmake"; }
# One configuration a line: NAME MODEL IMPL PRECISION (IMPL "none" for a model without an algebra).
registry_configs() { cmake -DCONFIGS=ON -P "$registry_root/cmake/list_registry.cmake"; }
# The baseline model (3dla), the models on a generated algebra, a model's algebra.
baseline_model() { registry_models | awk '$3 == 1 { print $1 }'; }
ga_models() { registry_models | awk '$2 != "-" { print $1 }'; }
algebra_of() { registry_models | awk -v m="$1" '$1 == m { print $2 }'; }
# Each model's fastest double configuration: its specialized one, or its only one.
fast_double_configs() { registry_configs | awk '$4 == "double" && ($3 == "specialized" || $3 == "none") { print $1 }'; }
