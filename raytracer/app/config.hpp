#pragma once
// A configuration of the ray tracer: a model, its implementation (the GA
// models' specialized or generic code; none for the LA models) and its float
// type. The registry (raytracer/models/registry.cmake) lists the models; the
// build makes one configuration per model, implementation and precision, and
// configs() lists them, in the registry's order.
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace rt {

enum class Impl { specialized, generic };
enum class Precision { f64, f32, long_double };  // long double: the accuracy reference only

struct Config {
  std::string_view model;    // the registry's NAME, "3dla"
  std::optional<Impl> impl;  // none for the models without a generated algebra
  Precision precision;

  // "MODEL-specialized-double", "3dla-double": the executable's name without "rt-".
  std::string name() const;
  // "MODEL specialized double", "3dla double": the same, for people.
  std::string label() const;
  friend bool operator==(const Config&, const Config&) = default;
};

std::string_view impl_name(std::optional<Impl> impl);          // "specialized", "generic", "none"
std::string_view precision_name(Precision p);                  // "double", "float", "long double"
std::optional<Impl> parse_impl(std::string_view s);            // specialized|generic, else nullopt
std::optional<Precision> parse_precision(std::string_view s);  // double|float, else nullopt

// A model of the registry.
struct ModelInfo {
  std::string_view name;       // "3dla"
  std::string_view header;     // "models/la3d.hpp"
  std::string_view type;       // "rt::LA3D"
  std::string_view algebra;    // the generated algebra it is built on; empty for the LA models
  std::string_view paper_row;  // the paper's Figure 4 row ("5D GA"); empty if the paper has none
  bool baseline;               // the model every ratio and image difference is taken against
  bool has_impls() const { return !algebra.empty(); }
};

// The registry's models, in its order.
std::span<const ModelInfo> models();
// The model named `name`, or null.
const ModelInfo* find_model(std::string_view name);
// The baseline model (3D LA).
const ModelInfo& baseline_model();
// The models' names, in the registry's order, between `separator`s, with `last` before the last one.
std::string model_names(std::string_view separator, std::string_view last);

// Every configuration built, in the registry's order.
std::span<const Config> configs();

}  // namespace rt
